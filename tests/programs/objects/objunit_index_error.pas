{ fpc: differs - the run-time error message names the line in objects.pas (TP printed an address) }
program objunit_index_error;
{ TCollection.At outside 0..Count-1 calls Error(coIndexError, Index), which TP's TCollection
  turns into run-time error 213 (collection index out of range); a descendant overriding
  Error sees the code and the index and may go on. }
uses Objects;

type
  PTolerant = ^TTolerant;
  TTolerant = object(TCollection)
    procedure Error(Code, Info: Integer); virtual;
  end;

procedure TTolerant.Error(Code, Info: Integer);
begin
  Writeln('collection error ', Code, ' at index ', Info);
end;

var
  T: TTolerant;
  C: TCollection;

begin
  T.Init(2, 0);
  T.Insert(nil);
  T.Insert(nil);
  Writeln('At(5) is nil: ', T.At(5) = nil);
  T.AtDelete(-1);
  T.Insert(nil); { Delta 0: full }
  Writeln('count ', T.Count);
  T.Done;
  C.Init(10, 10);
  C.Insert(nil);
  Writeln('At(1) of a collection of one:');
  C.At(1);
  Writeln('not reached');
end.
