{ error-at: 37, 38, 39, 40, 42 }
program ObjunitLocalAddress;
{ ForEach, FirstThat and LastThat call a far local routine with one item: the address of a
  nested routine is taken for a procedure or boolean function with no parameter or one
  pointer or var parameter. A routine with two parameters, a value parameter that is no
  pointer, an integer function or an untyped parameter cannot be called that way; and a
  nested routine is still no procedural value (TP's rule). }
uses Objects;

type
  TVisit = procedure(P: Pointer);

procedure Walk(C: PCollection);
var
  Count: Integer;
  V: TVisit;

  procedure Two(P: Pointer; N: Integer); far;
  begin
  end;

  procedure ByValue(N: Longint); far;
  begin
  end;

  function Counted(P: Pointer): Integer; far;
  begin
    Counted := 0;
  end;

  procedure Untyped(var X); far;
  begin
  end;

begin
  Count := 0;
  C^.ForEach(@Two);
  C^.ForEach(@ByValue);
  C^.FirstThat(@Counted);
  C^.ForEach(@Untyped);
  { a nested routine cannot be a procedural value }
  V := Two;
end;

begin
end.
