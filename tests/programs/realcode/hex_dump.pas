{ fpc: same }
{ HEXDUMP - dumps a file in hex and ASCII, 16 bytes a line, the way DEBUG's D command shows
  memory. The file is opened untyped with a record size of 16 (FileRec's RecSize tells the
  dump how much a record is), read with BlockRead, and the ASCII column is built in a
  null-terminated buffer. The program writes its own sample file first. }
program HexDump;

uses Dos;

const
  Hex: array[0..15] of Char = '0123456789ABCDEF';

var
  F: file;
  Rec: array[0..15] of Byte;
  Ascii: array[0..16] of Char;
  Got: Word;
  Offset: Longint;

procedure MakeSample;
var
  S: file;
  B: Byte;
  I: Integer;
  Msg: string;
begin
  Assign(S, 'SAMPLE.BIN');
  Rewrite(S, 1);
  Msg := 'Turbo Pascal 7.0'#13#10;
  BlockWrite(S, Msg[1], Length(Msg));
  for I := 0 to 39 do
  begin
    B := I * 13;
    BlockWrite(S, B, 1);
  end;
  Close(S);
end;

function HexByte(B: Byte): string;
begin
  HexByte := Hex[B shr 4] + Hex[B and $0F];
end;

function HexWord(W: Word): string;
begin
  HexWord := HexByte(Hi(W)) + HexByte(Lo(W));
end;

procedure DumpLine(Count: Word);
var
  I: Word;
begin
  Write(HexWord(Offset), '  ');
  for I := 0 to 15 do
  begin
    if I < Count then
      Write(HexByte(Rec[I]), ' ')
    else
      Write('   ');
    if I = 7 then
      Write(' ');
    if I >= Count then
      Ascii[I] := ' '
    else if (Rec[I] >= 32) and (Rec[I] < 127) then
      Ascii[I] := Chr(Rec[I])
    else
      Ascii[I] := '.';
  end;
  Ascii[Count] := #0;
  Writeln(' ', Ascii);
  Inc(Offset, Count);
end;

begin
  MakeSample;
  Assign(F, 'SAMPLE.BIN');
  Reset(F, 16);
  Writeln('SAMPLE.BIN: ', FileSize(F), ' records of ', FileRec(F).RecSize, ' bytes');
  Offset := 0;
  while not Eof(F) do
  begin
    BlockRead(F, Rec, 1, Got);
    DumpLine(16);
  end;
  Close(F);
  { the bytes after the last whole record, with a record size of 1 }
  Reset(F, 1);
  Writeln('in bytes: ', FileSize(F), ' (RecSize now ', FileRec(F).RecSize, ')');
  Seek(F, Offset);
  BlockRead(F, Rec, SizeOf(Rec), Got);
  if Got > 0 then
    DumpLine(Got);
  Seek(F, FileSize(F) - 3);
  BlockRead(F, Rec, 3, Got);
  Writeln('last ', Got, ' bytes: ', HexByte(Rec[0]), ' ', HexByte(Rec[1]), ' ', HexByte(Rec[2]));
  Close(F);
end.
