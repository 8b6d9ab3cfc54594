// nested: translated from nested.pas by roopc. Edit the Pascal source, not this file.
#include <roopl/pascal.hpp>
#include <functional>

#line 1 "nested.pas"
namespace nested {

#line 2 "nested.pas"
// Nested routines become lambdas capturing by reference; recursive and forward nested
//   routines become std::function; function results go through F_result.
#line 5 "nested.pas"
pas::integer Outer(pas::integer n) {
  pas::integer Outer_result{};
  pas::integer total{};
#line 9 "nested.pas"
  auto Add = [&](pas::integer x) -> void {
#line 11 "nested.pas"
    total = total + x;
  };
#line 14 "nested.pas"
  std::function<pas::integer(pas::integer)> Depth;
  Depth = [&](pas::integer k) -> pas::integer {
    pas::integer Depth_result{};
#line 16 "nested.pas"
    if (k == 0) {
      Depth_result = 0;
    } else {
      Depth_result = 1 + Depth(k - 1);
    }
#line 20 "nested.pas"
    Outer_result = total; // the enclosing function's result, from inside
    return Depth_result;
  };
  std::function<void(pas::integer)> Pong;
#line 25 "nested.pas"
  auto Ping = [&](pas::integer k) -> void {
#line 27 "nested.pas"
    Add(k);
    if (k > 0)
      Pong(k - 1);
  };
#line 32 "nested.pas"
  Pong = [&](pas::integer k) -> void {
#line 34 "nested.pas"
    Add(-k);
    if (k > 0)
      Ping(k - 1);
  };
#line 40 "nested.pas"
  total = 0;
  Add(n);
  Ping(4);
  if (Depth(n) != n)
    return Outer_result;
  Outer_result = total * 2;
  return Outer_result;
}

#line 48 "nested.pas"
void Later(pas::string &s);
#line 50 "nested.pas"
void Caller() {
#line 52 "nested.pas"
  pas::string s{};
#line 54 "nested.pas"
  s = "abc";
  Later(s);
  pas::Writeln(pas::Output, s);
}

void Later(pas::string &s) {
#line 61 "nested.pas"
  pas::AppendTo(s, '!');
}


#line 64 "nested.pas"
void main_program() {
  pas::Writeln(pas::Output, Outer(5));
  Caller();
}

} // namespace nested

int main(int argc, char **argv) {
  pas::Init(argc, argv);
  nested::main_program();
  pas::Halt(0);
}
