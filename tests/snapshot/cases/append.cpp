// append: translated from append.pas by roopc. Edit the Pascal source, not this file.
#include <roopl/pascal.hpp>

#line 1 "append.pas"
// In-place string appends (docs/codegen.md, expressions): s := s + x + ... becomes
//   pas::AppendTo(s, x, ...) when no other operand mentions s or calls a user
//   routine; otherwise the plain concatenation.
namespace append {

#line 7 "append.pas"
pas::string s{}, t{};
pas::String<8> s8{};
pas::integer i{};
#line 11 "append.pas"
pas::string Next() {
  pas::string Next_result{};
  Next_result = 'n';
  return Next_result;
}

#line 16 "append.pas"
void Add(pas::string &d, const pas::string &x) {
#line 18 "append.pas"
  pas::AppendTo(d, x, ',');
}


#line 21 "append.pas"
void main_program() {
  s = "";
  for (i = 1; i <= 3; ++i) {
#line 25 "append.pas"
    pas::Str(i, t);
    pas::AppendTo(s, t, ',');
  }
  s8 = "ab";
  pas::AppendTo(s8, pas::Copy(t, 1, 1), pas::Chr(pas::integer(65 + i)), "xyz");
  Add(s, t);
  s = s + s;
  s = t + s;
  s = s + Next();
  pas::AppendTo(s, (t + 'q'));
  pas::Writeln(pas::Output, s, s8);
}

} // namespace append

int main(int argc, char **argv) {
  pas::Init(argc, argv);
  append::main_program();
  pas::Halt(0);
}
