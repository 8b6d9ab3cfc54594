{ fpc: differs - Free Pascal's FileRec and TextRec hold the name as WideChars and a 256-byte buffer; TP 7's hold Chars and 128 bytes }
{ The rest of what TP 7 programs read and write through FileRec and TextRec: the Name field
  (and a name written there is the one the next Reset opens), the standard files' handles,
  TextRec's buffer fields and what SetTextBuf makes of them, UserData kept for the program,
  and the run-time error 102 of a file that was never assigned. }
program FileRecFields;

uses Dos, Strings;

var
  T, Log, Never: Text;
  Line: string;
  F: file;
  Big: array[1..2048] of Char;
  Code: Integer;

procedure Tag(var F; Value: Byte);
begin
  FileRec(F).UserData[1] := Value; { TP leaves UserData to the program }
end;

begin
  Assign(T, 'FIELDS.TXT');
  Writeln('Name: ', TextRec(T).Name, ' (', StrLen(TextRec(T).Name), ' characters)');
  Writeln('BufSize ', TextRec(T).BufSize, ', BufPtr is @Buffer: ', TextRec(T).BufPtr = @TextRec(T).Buffer);
  SetTextBuf(T, Big);
  Writeln('after SetTextBuf: BufSize ', TextRec(T).BufSize, ', BufPtr is @Big: ', TextRec(T).BufPtr = @Big);
  Rewrite(T);
  Writeln(T, 'the real file');
  Close(T);

  { a name written into the record is the file the next Reset opens }
  Assign(Log, 'NOWHERE.TXT');
  StrCopy(TextRec(Log).Name, 'FIELDS.TXT');
  Reset(Log);
  Readln(Log, Line);
  Writeln('read through the rewritten Name: ', Line);
  Close(Log);

  Writeln('Input handle ', TextRec(Input).Handle, ', Output handle ', TextRec(Output).Handle);
  Assign(F, 'FIELDS.TXT');
  Tag(F, 42);
  Writeln('UserData[1] = ', FileRec(F).UserData[1], ', name ', StrPas(FileRec(F).Name));
  Erase(F);

  { a file variable that was never assigned: Mode is 0 }
  Writeln('never assigned: Mode = ', TextRec(Never).Mode);
  {$I-}
  Reset(Never);
  {$I+}
  Code := IOResult;
  Writeln('Reset of an unassigned file: IOResult = ', Code);
end.
