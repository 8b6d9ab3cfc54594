{ PChar and null-terminated strings ($X+), and the file typecasts: the C++ each becomes
  (docs/codegen.md, "Null-terminated strings" and "Files"). }
program PCharMapping;

uses Dos, Strings;

type
  TName = array[0..15] of Char;

const
  Default: TName = 'NONAME';
  Greeting: PChar = 'hello';
  Items: array[1..2] of PChar = ('first', 'second');

var
  Buf: TName;
  P, Q: PChar;
  W: Word;
  F: file;
  T: Text;

begin
  P := 'literal';             { a writable null-terminated copy }
  Buf := 'short';             { padded with #0 }
  P := Buf;                   { the address of Buf[0] }
  Q := P + 2;
  W := Q - P;
  Inc(P, 3);
  P[0] := 'x';
  if (P > Q) and (P <> nil) then
    Writeln(P, Buf:20, StrLen(Buf));
  StrCopy(Buf, Greeting);
  Assign(T, Buf);
  Writeln(TextRec(T).Mode = fmClosed, FileRec(F).RecSize);
  Seek(file(F), W);
end.
