{ fpc: same }
{ Typed constants with null-terminated strings, as TP 7 programs declared their message
  tables: zero-based character arrays initialised by shorter constants (the rest #0), PChar
  constants pointing at string constants or at such an array, arrays and records of them. }
program PCharConsts;

type
  TFileName = array[0..79] of Char;
  TCommand = record
    Key: Char;
    Help: PChar;
  end;

const
  FileNameBuf: TFileName = 'TEST.PAS';
  FileNamePtr: PChar = @FileNameBuf;
  Greeting: PChar = 'Hello from a typed constant';
  Empty: PChar = '';
  NoName: PChar = nil;
  Months: array[1..4] of PChar = ('January', 'February', 'March', 'April');
  Commands: array[0..2] of TCommand = (
    (Key: 'L'; Help: 'load a file'),
    (Key: 'S'; Help: 'save the file'),
    (Key: 'Q'; Help: 'quit'));
  Short: array[0..3] of Char = 'ab';

var
  I: Integer;
  Total: Integer;

function Length0(P: PChar): Integer;
var
  N: Integer;
begin
  N := 0;
  if P <> nil then
    while P[N] <> #0 do
      Inc(N);
  Length0 := N;
end;

begin
  Writeln(FileNameBuf, ' / ', FileNamePtr, ' / ', Greeting);
  Writeln('empty: [', Empty, '] ', Length0(Empty), ', nil: ', NoName = nil);
  Total := 0;
  for I := 1 to 4 do
  begin
    Write(Months[I], ' ');
    Inc(Total, Length0(Months[I]));
  end;
  Writeln('(', Total, ' letters)');
  for I := 0 to 2 do
    Writeln('  ', Commands[I].Key, '  ', Commands[I].Help);
  Writeln('Short: ', Ord(Short[0]), ' ', Ord(Short[1]), ' ', Ord(Short[2]), ' ', Ord(Short[3]));
  { the PChar constant points into the array: a change shows through it }
  FileNameBuf[0] := 'B';
  Writeln(FileNamePtr);
  { and typed constants are variables: the pointer may be moved }
  Greeting := Greeting + 6;
  Writeln(Greeting);
end.
