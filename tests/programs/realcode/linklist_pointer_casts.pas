{ fpc: same }
{ LINKLIST.PAS - one set of list routines for every kind of node, from a
  1990 library disk: a node starts with its Next pointer, the routines
  take "var Head: Pointer" and the caller passes Pointer(MyList), a
  typecast of its own typed pointer, which Turbo Pascal treats as that
  very variable.  The report goes through a text file with a buffer on
  the heap (SetTextBuf(F, Buf^, Size)). }
program LinkList;

type
  PLink = ^TLink;
  TLink = record
    Next: PLink;
  end;

  PName = ^TName;
  TName = record
    Next: PName;
    Name: string[15];
  end;

  PScore = ^TScore;
  TScore = record
    Next: PScore;
    Points: integer;
  end;

var
  Names: PName;
  Scores: PScore;
  N: PName;
  S: PScore;
  Total: integer;
  F: Text;
  Buf: Pointer;
  Line: string;

procedure Push(var Head: Pointer; Node: Pointer);
begin
  PLink(Node)^.Next := Head;
  Head := Node;
end;

procedure Reverse(var Head: Pointer);
var Done, Rest, This: PLink;
begin
  Done := nil;
  Rest := Head;
  while Rest <> nil do
  begin
    This := Rest;
    Rest := Rest^.Next;
    This^.Next := Done;
    Done := This;
  end;
  Head := Done;
end;

function Count(Head: Pointer): integer;
var K: integer;
begin
  K := 0;
  while Head <> nil do
  begin
    Inc(K);
    Head := PLink(Head)^.Next;
  end;
  Count := K;
end;

procedure AddName(const S: string);
var P: PName;
begin
  New(P);
  P^.Name := S;
  Push(Pointer(Names), P);
end;

procedure AddScore(V: integer);
var P: PScore;
begin
  New(P);
  P^.Points := V;
  Push(Pointer(Scores), P);
end;

begin
  Names := nil; Scores := nil;
  AddName('Ada'); AddName('Brian'); AddName('Carol'); AddName('Dennis');
  AddScore(12); AddScore(7); AddScore(31);
  Reverse(Pointer(Names));
  GetMem(Buf, 2048);
  Assign(F, 'REPORT.TXT');
  Rewrite(F);
  SetTextBuf(F, Buf^, 2048);
  Writeln(F, Count(Names), ' names, ', Count(Scores), ' scores');
  N := Names;
  while N <> nil do
  begin
    Writeln(F, '  ', N^.Name);
    N := N^.Next;
  end;
  Total := 0;
  S := Scores;
  while S <> nil do
  begin
    Total := Total + S^.Points;
    S := S^.Next;
  end;
  Writeln(F, 'total ', Total);
  Close(F);
  Reset(F);
  while not Eof(F) do
  begin
    Readln(F, Line);
    Writeln(Line);
  end;
  Close(F);
  Erase(F);
  { the list head set through the typecast }
  Pointer(Scores) := nil;
  Writeln('scores left: ', Count(Scores));
  FreeMem(Buf, 2048);
end.
