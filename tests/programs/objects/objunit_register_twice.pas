{ fpc: differs - the run-time error message names the line in objects.pas (TP printed an address) }
program objunit_register_twice;
{ RegisterType of an ObjType already registered is run-time error 212 (stream registration
  error); registering RObjects' types twice is the classic way to meet it. }
uses Objects;

begin
  RegisterObjects;
  Writeln('registered once');
  RegisterType(RStringCollection);
  Writeln('not reached');
end.
