{ fpc: same }
{ FCOPY.PAS - copies a file through a buffer on the heap, in blocks of
  BufSize bytes, and checks the copy.  The buffer is an untyped pointer:
  Buf^ goes to BlockRead and BlockWrite, FillChar and Move, and is looked
  at through a typecast to an array of bytes, as TP programmers did. }
program FCopy;

const
  BufSize = 512;

type
  TBytes = array[0..65519] of byte;

var
  Buf, Spare: Pointer;
  Src, Dst: file;
  Got, Put: word;
  Blocks, I: integer;
  Total, Sum1, Sum2: longint;

{ 60 lines of text with DOS line ends, written as bytes }
procedure MakeSample(const Name: string);
var L: integer; F: file; S, N: string;
begin
  Assign(F, Name);
  Rewrite(F, 1);
  for L := 1 to 60 do
  begin
    Str(L: 3, N);
    S := 'line ' + N + ': the quick brown fox jumps over the lazy dog'#13#10;
    BlockWrite(F, S[1], Length(S));
  end;
  Close(F);
end;

function CheckSum(const Name: string): longint;
var F: file; N: word; S: longint; K: integer;
begin
  S := 0;
  Assign(F, Name);
  Reset(F, 1);
  repeat
    BlockRead(F, Buf^, BufSize, N);
    for K := 0 to N - 1 do
      S := (S * 31 + TBytes(Buf^)[K]) mod 65521;
  until N = 0;
  Close(F);
  CheckSum := S;
end;

begin
  MakeSample('SAMPLE.TXT');
  GetMem(Buf, BufSize);
  GetMem(Spare, BufSize);
  FillChar(Buf^, BufSize, 0);
  Assign(Src, 'SAMPLE.TXT'); Reset(Src, 1);
  Assign(Dst, 'COPY.TXT'); Rewrite(Dst, 1);
  Blocks := 0; Total := 0;
  repeat
    BlockRead(Src, Buf^, BufSize, Got);
    { keep a second copy of the block, then write it from there }
    Move(Buf^, Spare^, Got);
    BlockWrite(Dst, Spare^, Got, Put);
    Inc(Blocks);
    Total := Total + Put;
  until (Got = 0) or (Put <> Got);
  Close(Src); Close(Dst);
  Writeln(Blocks, ' blocks, ', Total, ' bytes copied');
  Sum1 := CheckSum('SAMPLE.TXT');
  Sum2 := CheckSum('COPY.TXT');
  Writeln('checksums ', Sum1, ' ', Sum2);
  if Sum1 = Sum2 then Writeln('copy verified') else Writeln('COPY DIFFERS');
  { the last block read: its first bytes as text }
  Reset(Src, 1);
  Seek(Src, 7 * 55);      { 55 bytes a line: the start of line 8 }
  BlockRead(Src, Buf^, 52, Got);
  Close(Src);
  for I := 0 to 50 do Write(Chr(TBytes(Buf^)[I]));
  Writeln;
  FreeMem(Spare, BufSize);
  FreeMem(Buf, BufSize);
  Erase(Src);
  Assign(Dst, 'COPY.TXT'); Erase(Dst);
end.
