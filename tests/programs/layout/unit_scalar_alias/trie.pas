unit Trie;
{ A dictionary unit in the style of the LZ compressors of the time: array
  "pointers" are an alias of Integer, exported with variables and typed
  constants of that alias }
interface
const
  MaxNodes = 64;
type
  NodePtr = Integer; { arrays hold the linked structure }
  NodeCount = 0..MaxNodes;
var
  DictSize: NodePtr;
  Children: array[1..MaxNodes] of NodePtr;
  Used: NodeCount;
const
  NilPtr: NodePtr = 0;
  MaxPtr: NodePtr = MaxNodes;
procedure AddNode(Parent: NodePtr; var Node: NodePtr);
implementation
procedure AddNode(Parent: NodePtr; var Node: NodePtr);
begin
  Inc(DictSize);
  Node := DictSize;
  if Parent <> NilPtr then
    Children[Parent] := Node;
  Inc(Used);
end;
end.
