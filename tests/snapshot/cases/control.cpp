// control: translated from control.pas by roopc. Edit the Pascal source, not this file.
#include <roopl/pascal.hpp>

#line 1 "control.pas"
namespace control {

#line 2 "control.pas"
// Statements: if/else chains, case with lists, ranges and else, while, repeat, for downto,
//   with, goto.
#line 6 "control.pas"
struct Rec {
  pas::integer a;
  pas::integer b;
};
pas::integer i{}, n{};
pas::Char ch{};
Rec r{};
bool done{};

#line 14 "control.pas"
void main_program() {
  n = 0;
  for (i = 10; i >= 1; --i) {
    if (pas::Mod(i, 3) == 0) {
      n = n + i;
    } else if (pas::Mod(i, 3) == 1) {
#line 21 "control.pas"
      n = n - 1;
      pas::Writeln(pas::Output, "one ", i);
    } else {
    }
  }
  ch = 'q';
  switch (ch) {
    case 'a':
    case 'e':
    case 'i':
    case 'o':
    case 'u':
#line 28 "control.pas"
      pas::Writeln(pas::Output, "vowel");
      break;
    case 'b' ... 'd':
    case 'f' ... 'h':
#line 29 "control.pas"
      pas::Writeln(pas::Output, "early consonant");
      break;
#line 30 "control.pas"
    default:
      pas::Writeln(pas::Output, "late consonant");
      pas::Writeln(pas::Output, '(', ch, ')');
      break;
  }
#line 34 "control.pas"
  done = false;
  while (!done) {
#line 37 "control.pas"
    n = n + 1;
    done = (n > 20) || ((pas::Mod(n, 7) == 0) && (n > 3));
  }
  do {
    n = n - 5;
  } while (!(n < 0));
  {
    auto &with1 = r;
    with1.a = 1;
    with1.b = with1.a + 1;
  }
  if (r.b == 2)
    goto L_99;
  pas::Writeln(pas::Output, "skipped");
  L_99:
  pas::Writeln(pas::Output, n, ' ', r.a, r.b);
}

} // namespace control

int main(int argc, char **argv) {
  pas::Init(argc, argv);
  control::main_program();
  pas::Halt(0);
}
