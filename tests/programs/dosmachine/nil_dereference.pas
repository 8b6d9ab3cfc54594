{ fpc: differs - FPC reports its access violation as error 216 with an address and a backtrace }
{ The classic linked-list slip: a loop that walks one node past the end dereferences nil.
  Under Borland Pascal's protected mode that was run-time error 216 (general protection
  fault), and it is here: at the line, after the numbers written before it. }
program NilDereference;

type
  PNode = ^TNode;
  TNode = record
    Value: Integer;
    Next: PNode;
  end;

var
  Head, P: PNode;
  I, Sum: Integer;

begin
  Head := nil;
  for I := 1 to 3 do
  begin
    New(P);
    P^.Value := I * 10;
    P^.Next := Head;
    Head := P;
  end;
  P := Head;
  Sum := 0;
  for I := 1 to 4 do { one node too many }
  begin
    Sum := Sum + P^.Value;
    Write(P^.Value, ' ');
    P := P^.Next;
  end;
  Writeln('sum ', Sum);
end.
