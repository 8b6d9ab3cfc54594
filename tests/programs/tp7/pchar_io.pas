{ fpc: same }
{ The standard procedures TP 7 applies to null-terminated strings: Readln into a zero-based
  character array (a line, at most High(A) characters, then #0), Val of a PChar or array,
  Assign and Rename with PChar names, Write of both with widths. }
program PCharIO;

type
  TLine = array[0..40] of Char;
  TShort = array[0..5] of Char;

var
  Line: TLine;
  Short: TShort;
  Name, NewName: PChar;
  Code, N: Integer;
  R: Real;
  F: Text;
  Total: Longint;

begin
  { the input: a title, numbers one per line, a long line, an empty line }
  Readln(Line);
  Writeln('title: [', Line, ']');
  Total := 0;
  repeat
    Readln(Line);
    Val(Line, N, Code);
    if Code = 0 then
    begin
      Writeln(Line:8, ' -> ', N);
      Inc(Total, N);
    end
    else
      Writeln('not a number: [', Line, '] at ', Code);
  until Code <> 0;
  Writeln('total ', Total);
  Readln(Short);
  Writeln('short: [', Short, '] #', Ord(Short[5]));
  Readln(Short);
  Writeln('empty: [', Short, '] #', Ord(Short[0]));
  Line := '  3.25';
  Val(Line, R, Code);
  Writeln('real: ', R:0:2, ' code ', Code);

  { file names as PChars }
  Name := 'PCHARIO.TMP';
  NewName := 'PCHARIO.TXT';
  Assign(F, Name);
  Rewrite(F);
  Writeln(F, 'written through a PChar name');
  Close(F);
  Rename(F, NewName);
  Assign(F, NewName);
  Reset(F);
  Readln(F, Line);
  Close(F);
  Erase(F);
  Writeln('read back: ', Line);
end.
