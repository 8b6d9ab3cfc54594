{ fpc: differs - segment:offset pairs of the DOS machine; FPC on Unix has a flat memory }
{ Seg, Ofs and Ptr the way programs used them: globals share the data segment DSeg, locals
  lie in the stack segment SSeg, the distance of two fields is the difference of their
  offsets, Ptr(Seg(x), Ofs(x)) is @x, Mem through a variable's pair reads its bytes, the
  stack pointer SPtr falls as calls nest, and PrefixSeg leads to the PSP (the command tail at
  offset $80, the environment's segment at $2C). The pairs themselves are the machine's, so
  only their relations are printed. }
program Segments;

type
  TPair = record
    Low, High: Longint;
  end;

var
  A: Integer;
  B: Longint;
  Pair: TPair;
  P: ^Longint;
  EnvSeg: Word;
  I: Integer;
  Name: string;

function Depth(N: Integer): Word;
var
  Local: Integer;
begin
  Local := N;
  if N = 0 then
    Depth := SPtr
  else
    Depth := Depth(N - 1) + Local * 0;
end;

procedure Locals;
var
  X: Integer;
begin
  X := 1;
  Writeln('a local is in the stack segment: ', Seg(X) = SSeg, ', not in the data: ',
    Seg(X) <> DSeg);
  Writeln('SPtr falls as calls nest: ', Depth(5) < Depth(0));
end;

begin
  Writeln('two globals share a segment: ', Seg(A) = Seg(B));
  Writeln('that segment is DSeg: ', Seg(A) = DSeg);
  Writeln('Ofs(Pair.High) - Ofs(Pair.Low) = ', Ofs(Pair.High) - Ofs(Pair.Low));
  B := $11223344;
  P := Ptr(Seg(B), Ofs(B));
  Writeln('Ptr(Seg(B), Ofs(B)) = @B: ', P = @B, ', P^ = B: ', P^ = B);
  Writeln('Mem through B''s pair: ', Mem[Seg(B):Ofs(B)], ' (the low byte, $44), MemW of the high word: ',
    MemW[Seg(B):Ofs(B) + 2]);
  MemW[Seg(B):Ofs(B) + 2] := 0;
  Writeln('written back through MemW: B = ', B);
  New(P);
  P^ := 7;
  Writeln('a heap pointer round-trips: ', Ptr(Seg(P^), Ofs(P^)) = P);
  Dispose(P);
  Writeln('Ptr(0, 0) is nil: ', Ptr(0, 0) = nil);
  Locals;
  Writeln('command tail length: ', Mem[PrefixSeg:$80]);
  EnvSeg := MemW[PrefixSeg:$2C];
  Write('the environment holds PATH: ');
  I := 0;
  Name := '';
  while (Mem[EnvSeg:I] <> 0) and (Name <> 'PATH=') do
  begin
    Name := '';
    while Mem[EnvSeg:I] <> 0 do
    begin
      if Length(Name) < 5 then
        Name := Name + Chr(Mem[EnvSeg:I]);
      Inc(I);
    end;
    Inc(I);
  end;
  Writeln(Name = 'PATH=');
  Writeln('int 20h opens the PSP: ', MemW[PrefixSeg:0] = $20CD);
end.
