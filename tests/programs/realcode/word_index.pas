{ fpc: same }
{ WORDIDX - builds a concordance of a text: every word (letters only, folded to lower case
  with StrLower) goes into a binary tree whose keys are null-terminated strings on the heap
  (StrNew), compared with StrComp; each node keeps the count and the first line number. The
  tree is printed in order, then freed with StrDispose and Dispose. }
program WordIdx;

uses Strings;

type
  PNode = ^TNode;
  TNode = record
    Word: PChar;
    Count, FirstLine: Integer;
    Left, Right: PNode;
  end;

var
  Root: PNode;
  Line: array[0..255] of Char;
  LineNo, Words, Distinct: Integer;

procedure Insert(var T: PNode; W: PChar);
var
  C: Integer;
begin
  if T = nil then
  begin
    New(T);
    T^.Word := StrNew(W);
    T^.Count := 1;
    T^.FirstLine := LineNo;
    T^.Left := nil;
    T^.Right := nil;
    Inc(Distinct);
  end
  else
  begin
    C := StrComp(W, T^.Word);
    if C < 0 then
      Insert(T^.Left, W)
    else if C > 0 then
      Insert(T^.Right, W)
    else
      Inc(T^.Count);
  end;
end;

function IsLetter(C: Char): Boolean;
begin
  IsLetter := UpCase(C) in ['A'..'Z'];
end;

procedure ScanLine(P: PChar);
var
  W: array[0..63] of Char;
  Start: PChar;
begin
  while P^ <> #0 do
  begin
    while (P^ <> #0) and not IsLetter(P^) do
      Inc(P);
    if P^ = #0 then
      Break;
    Start := P;
    while IsLetter(P^) do
      Inc(P);
    StrLCopy(W, Start, P - Start);
    StrLower(W);
    Insert(Root, W);
    Inc(Words);
  end;
end;

procedure Print(T: PNode);
begin
  if T = nil then
    Exit;
  Print(T^.Left);
  Writeln(T^.Word, '': 14 - StrLen(T^.Word), T^.Count: 3, '   line ', T^.FirstLine);
  Print(T^.Right);
end;

procedure Free(var T: PNode);
begin
  if T = nil then
    Exit;
  Free(T^.Left);
  Free(T^.Right);
  StrDispose(T^.Word);
  Dispose(T);
  T := nil;
end;

function Height(T: PNode): Integer;
var
  L, R: Integer;
begin
  if T = nil then
    Height := 0
  else
  begin
    L := Height(T^.Left);
    R := Height(T^.Right);
    if L > R then Height := L + 1 else Height := R + 1;
  end;
end;

begin
  Root := nil;
  LineNo := 0;
  Words := 0;
  Distinct := 0;
  while not Eof do
  begin
    Readln(Line);
    Inc(LineNo);
    ScanLine(Line);
  end;
  Print(Root);
  Writeln(Words, ' words, ', Distinct, ' different, tree height ', Height(Root));
  Free(Root);
  Writeln('freed: ', Root = nil);
end.
