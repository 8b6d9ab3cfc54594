{ fpc: differs - the run-time error message names the line in objects.pas (TP printed an address) }
program objunit_abstract;
{ TSortedCollection.Compare is abstract: a sorted collection whose type does not override it
  stops at the second Insert with run-time error 211 (call of an abstract method), as does
  any method that calls Abstract. }
uses Objects;

var
  S: TSortedCollection;

begin
  S.Init(4, 4);
  S.Insert(NewStr('one'));
  Writeln('one item needs no comparison');
  S.Insert(NewStr('two'));
  Writeln('not reached');
end.
