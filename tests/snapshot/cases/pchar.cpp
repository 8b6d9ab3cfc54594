// pcharmapping: translated from pchar.pas by roopc. Edit the Pascal source, not this file.
#include <roopl/pascal.hpp>
#include <roopl/units/dos.hpp>
#include <roopl/units/strings.hpp>

#line 1 "pchar.pas"
// PChar and null-terminated strings ($X+), and the file typecasts: the C++ each becomes
//   (docs/codegen.md, "Null-terminated strings" and "Files").
namespace pcharmapping {

#line 8 "pchar.pas"
using TName = pas::Array<pas::Char, 0, 15>;
#line 11 "pchar.pas"
TName Default = pas::FromCharsPadded<TName>("NONAME");
pas::PChar Greeting = pas::PCharLit<"hello">();
pas::Array<pas::PChar, 1, 2> Items = {{pas::PCharLit<"first">(), pas::PCharLit<"second">()}};
#line 16 "pchar.pas"
TName Buf{};
pas::PChar P{}, Q{};
pas::word W{};
pas::UntypedFile F{};
pas::Text T{};

void main_program() {
  P = pas::PCharLit<"literal">(); // a writable null-terminated copy
  Buf = pas::FromCharsPadded<TName>("short"); // padded with #0
  P = pas::PCharOf(Buf); // the address of Buf[0]
  Q = P + 2;
  W = pas::PCharDiff(Q, P);
  pas::Inc(P, 3);
  P[0] = 'x';
  if ((P > Q) && (P != nullptr))
    pas::Write(pas::Output, pas::ZStr(P)), pas::Write(pas::Output, pas::Fmt(pas::ZStr(Buf), 20)), pas::Writeln(pas::Output, strings::StrLen(pas::PCharOf(Buf)));
  strings::StrCopy(pas::PCharOf(Buf), Greeting);
  pas::Assign(T, pas::ZStr(Buf));
  pas::Writeln(pas::Output, pas::Reinterpret<dos::TextRec>(T).Mode == dos::fmClosed, pas::Reinterpret<dos::FileRec>(F).RecSize);
  pas::Seek(pas::Reinterpret<pas::UntypedFile>(F), W);
}

} // namespace pcharmapping

int main(int argc, char **argv) {
  pas::Init(argc, argv);
  pcharmapping::main_program();
  pas::Halt(0);
}
