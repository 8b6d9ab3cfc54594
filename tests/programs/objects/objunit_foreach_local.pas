{ fpc: same }
program objunit_foreach_local;
{ ForEach, FirstThat and LastThat with far local routines, as Turbo Vision requires: the
  routine is declared inside the caller, reads and writes the caller's locals and
  parameters, may itself call ForEach with a routine of its own, and may be a function of
  any name. Two nesting levels, recursion through the collection of a tree, a var
  parameter taking the item itself. }
uses Objects;

type
  PNode = ^TNode;
  TNode = object(TObject)
    Name: String[12];
    Size: Longint;
    Kids: PCollection;
    constructor Init(AName: String; ASize: Longint);
    destructor Done; virtual;
    procedure Add(Kid: PNode);
  end;

constructor TNode.Init(AName: String; ASize: Longint);
begin
  inherited Init;
  Name := AName;
  Size := ASize;
  Kids := New(PCollection, Init(4, 4));
end;

destructor TNode.Done;
begin
  Dispose(Kids, Done);
  inherited Done;
end;

procedure TNode.Add(Kid: PNode);
begin
  Kids^.Insert(Kid);
end;

{ the total size of a tree: the local procedure sums into the caller's variable and recurses }
function TreeSize(N: PNode): Longint;
var
  Sum: Longint;

  procedure AddKid(Kid: PNode); far;
  begin
    Inc(Sum, TreeSize(Kid));
  end;

begin
  Sum := N^.Size;
  N^.Kids^.ForEach(@AddKid);
  TreeSize := Sum;
end;

{ an outline: the local procedure reads the caller's Depth parameter }
procedure Outline(N: PNode; Depth: Integer);

  procedure ShowKid(Kid: PNode); far;
  begin
    Outline(Kid, Depth + 1);
  end;

begin
  Writeln('': Depth * 2, N^.Name, ' ', N^.Size);
  N^.Kids^.ForEach(@ShowKid);
end;

{ FirstThat and LastThat with a local function reading two locals of the caller }
procedure Search(N: PNode; Low, High: Longint);
var
  Found: PNode;
  Tests: Integer;

  function InRange(Kid: PNode): Boolean; far;
  begin
    Inc(Tests);
    InRange := (Kid^.Size >= Low) and (Kid^.Size <= High);
  end;

begin
  Tests := 0;
  Found := N^.Kids^.FirstThat(@InRange);
  Write('first in ', Low, '..', High, ': ');
  if Found = nil then Write('none') else Write(Found^.Name);
  Write(' after ', Tests, ' tests; last: ');
  Tests := 0;
  Found := N^.Kids^.LastThat(@InRange);
  if Found = nil then Write('none') else Write(Found^.Name);
  Writeln(' after ', Tests, ' tests');
end;

{ two levels of nesting: the innermost routine writes a local of the outermost one }
procedure CountLeaves(N: PNode);
var
  Leaves, Inner: Integer;

  procedure Visit(Kid: PNode);

    procedure Step(K: PNode); far;
    begin
      Visit(K);
    end;

  begin
    if Kid^.Kids^.Count = 0 then
      Inc(Leaves)
    else
    begin
      Inc(Inner);
      Kid^.Kids^.ForEach(@Step);
    end;
  end;

begin
  Leaves := 0;
  Inner := 0;
  Visit(N);
  Writeln('leaves ', Leaves, ', inner nodes ', Inner);
end;

{ a var parameter takes the item itself }
procedure Grow(N: PNode; By: Longint);

  procedure GrowKid(var Kid: TNode); far;
  begin
    Kid.Size := Kid.Size + By;
  end;

begin
  N^.Kids^.ForEach(@GrowKid);
end;

var
  Root, Src: PNode;

begin
  Root := New(PNode, Init('root', 1));
  Src := New(PNode, Init('src', 10));
  Src^.Add(New(PNode, Init('main.pas', 1200)));
  Src^.Add(New(PNode, Init('util.pas', 800)));
  Src^.Add(New(PNode, Init('view.pas', 2500)));
  Root^.Add(Src);
  Root^.Add(New(PNode, Init('readme', 300)));
  Root^.Add(New(PNode, Init('data', 5)));
  PNode(Root^.Kids^.At(2))^.Add(New(PNode, Init('a.dat', 4096)));
  Outline(Root, 0);
  Writeln('total ', TreeSize(Root));
  Search(Src, 700, 1500);
  Search(Src, 3000, 4000);
  Search(Root, 1, 400);
  CountLeaves(Root);
  Grow(Src, 100);
  Outline(Src, 1);
  Dispose(Root, Done);
end.
