// arith16: translated from arith16.pas by roopc. Edit the Pascal source, not this file.
#include <roopl/pascal.hpp>

#line 1 "arith16.pas"
namespace arith16 {

#line 2 "arith16.pas"
// TP computes integer arithmetic in 16 bits: the emitter narrows where C++ would not.
#line 4 "arith16.pas"
pas::integer i{}, j{}, k{};
pas::word w{};
pas::byte b{};
pas::longint l{};
pas::RoundedReal r{};

#line 9 "arith16.pas"
void main_program() {
  i = 20000;
  j = 2;
  pas::Writeln(pas::Output, pas::integer(i * j)); // -25536 in TP
  k = i * j + 1; // stored: no cast needed
  l = pas::integer(i * j); // still computed in 16 bits
  l = pas::longint(i) * j; // 40000
  w = 65535;
  w = w + 1;
  b = 255;
  pas::Writeln(pas::Output, pas::integer(b + 1), ' ', w, ' ', k, ' ', l);
  pas::Writeln(pas::Output, pas::Div(i, 3), ' ', pas::integer(-pas::Mod(i, 7)), ' ', pas::Shl(i, 2), ' ', pas::Shr(w, 1));
  pas::Writeln(pas::Output, pas::byte(~b), ' ', i & 0xFF, ' ', i | 1, ' ', i ^ j);
  r = pas::Divide(i, j) + 0.5;
  pas::Writeln(pas::Output, pas::Fmt(r, 0, 2), ' ', pas::Round(2.5), ' ', pas::Trunc(-2.5), ' ', pas::Abs(pas::integer(-i)), ' ', pas::Sqr(j));
  pas::Writeln(pas::Output, -32768, ' ', pas::MaxInt, ' ', pas::MaxLongint);
}

} // namespace arith16

int main(int argc, char **argv) {
  pas::Init(argc, argv);
  arith16::main_program();
  pas::Halt(0);
}
