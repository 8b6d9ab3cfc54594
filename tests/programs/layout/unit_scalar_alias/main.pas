{ fpc: same }
program UnitScalarAlias;
uses Trie;
var
  A, B, C: NodePtr;
begin
  DictSize := 0;
  AddNode(NilPtr, A);
  AddNode(A, B);
  AddNode(B, C);
  Writeln(A, ' ', B, ' ', C, ' of ', MaxPtr, ', used ', Used);
  Writeln(Children[A], ' ', Children[B], ' ', SizeOf(NodePtr), ' ', SizeOf(Children));
end.
