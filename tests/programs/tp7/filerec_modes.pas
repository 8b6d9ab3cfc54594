{ fpc: same }
{ FileRec(F) and TextRec(T), the Dos unit's records behind every file variable: Mode follows
  Assign, Reset, Rewrite, Append and Close (fmClosed, fmInput, fmOutput, fmInOut), RecSize is
  an untyped file's record size or a typed file's component size; a
  routine with an untyped var parameter tells an open file from a closed one, as TP 7
  programs did. file(F) sees a typed file as an untyped one. }
program FileRecModes;

uses Dos;

type
  TPoint = record
    X, Y: Integer;
  end;

var
  T: Text;
  U: file;
  P: file of TPoint;
  Pt: TPoint;
  Buf: array[1..4] of Byte;
  Got: Word;

function ModeName(Mode: Word): string;
begin
  case Mode of
    fmClosed: ModeName := 'fmClosed';
    fmInput: ModeName := 'fmInput';
    fmOutput: ModeName := 'fmOutput';
    fmInOut: ModeName := 'fmInOut';
  else
    ModeName := 'not assigned';
  end;
end;

function IsOpen(var F): Boolean;
begin
  IsOpen := FileRec(F).Mode <> fmClosed;
end;

procedure ShowText(const When: string);
begin
  Writeln('text ', When, ': ', ModeName(TextRec(T).Mode), ', open: ', IsOpen(T));
end;

procedure ShowFile(const When: string; var F);
begin
  with FileRec(F) do
    Writeln('file ', When, ': ', ModeName(Mode), ', RecSize ', RecSize);
end;

begin
  Assign(T, 'MODES.TXT');
  ShowText('after Assign');
  Rewrite(T);
  ShowText('after Rewrite');
  Writeln(T, 'first line');
  Close(T);
  ShowText('after Close');
  Append(T);
  ShowText('after Append');
  Writeln(T, 'second line');
  Close(T);
  Reset(T);
  ShowText('after Reset');
  Close(T);
  Writeln('Input: ', ModeName(TextRec(Input).Mode), ', Output: ', ModeName(TextRec(Output).Mode));

  Assign(P, 'MODES.DAT');
  Rewrite(P);
  ShowFile('typed, Rewrite', P);
  Pt.X := 1; Pt.Y := 2;
  Write(P, Pt);
  Pt.X := 3; Pt.Y := 4;
  Write(P, Pt);
  Close(P);
  ShowFile('typed, Close', P);

  Assign(U, 'MODES.DAT');
  Reset(U, 1);
  ShowFile('untyped, Reset(U, 1)', U);
  BlockRead(U, Buf, 4, Got);
  Writeln('read ', Got, ' bytes, first ', Buf[1], ', size ', FileSize(U), ' records');
  Close(U);
  Reset(U);
  ShowFile('untyped, Reset(U)', U);
  Close(U);

  { a typed file read as bytes through file(P) }
  Reset(P);
  Seek(P, 1);
  BlockRead(file(P), Pt, 1, Got);
  Writeln('through file(P): X = ', Pt.X, ', Y = ', Pt.Y, ', ', Got, ' record');
  Close(P);
  Erase(P);
  Erase(T);
  ShowFile('after Erase', P);
end.
