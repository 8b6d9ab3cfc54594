{ fpc: differs - Free Pascal rejects a zero-based array as the value of a PChar typed constant (TP 7's manual example), and its Str into a character array adds no #0 }
{ The Language Guide's examples of null-terminated strings that only Turbo Pascal takes as
  written: a PChar typed constant initialised with a zero-based array, Str into such an
  array (at most High(A) characters, then #0), and $X- switching the rules off: a
  zero-based array is then written whole, as any array of characters. }
program PCharTPOnly;

type
  TFileName = array[0..79] of Char;

const
  FileNameBuf: TFileName = 'TEST.PAS';
  FileNamePtr: PChar = FileNameBuf;

var
  Num: array[0..7] of Char;
  Tiny: array[0..3] of Char;
  X: Real;

begin
  Writeln(FileNamePtr);
  Str(12345, Num);
  Writeln('[', Num, '] #', Ord(Num[5]));
  Str(-42:6, Num);
  Writeln('[', Num, ']');
  X := 2.5;
  Str(X:0:3, Num);
  Writeln('[', Num, ']');
  Str(123456, Tiny); { three characters fit, then the #0 }
  Writeln('[', Tiny, ']');
{$X-}
  Tiny[1] := #0;
  Write('[', Tiny, ']');
{$X+}
  Writeln(' -> [', Tiny, ']');
end.
