{ error-at: 21, 22, 23, 24, 25, 26 }
{ Variable typecasts of files follow TP's size rule: a text file is a TextRec, a typed or
  untyped file a FileRec; only variables can be typecast }
program FileRecTypecasts;

uses Dos;

type
  TSmall = record
    Handle, Mode: Word;
  end;

var
  T: Text;
  F: file;
  R: TSmall;
  W: Word;

begin
  W := TextRec(T).Mode + FileRec(F).Mode;
  W := FileRec(T).Mode;
  W := TextRec(F).Mode;
  Reset(file(T));
  Reset(Text(F));
  W := TSmall(F).Mode;
  Reset(file(R));
end.
