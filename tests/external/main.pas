{ Calls of external routines: C++ definitions in geom_impl.cpp, declared by the unit Geom and
  by the program itself; external routines as procedural values (assigned to procedural
  variables and passed to a procedural parameter), whose C++ takes natural types. }
program ExternalDemo;

uses Geom;

type
  TCounter = record
    Count: Longint;
  end;
  TBinary = function(A, B: Real): Real;
  TIntFn = function(N: Integer): Integer;
  TAccumulate = procedure(var Total: Real; var Calls: Integer; X: Real);

var
  P: TPoint;
  V: TVector;
  C: TCounter;
  I: Integer;
  Op: TBinary;
  Twice2: TIntFn;
  Acc: TAccumulate;
  Total: Real;
  Calls: Integer;

procedure Bump(var C: TCounter; By: Integer); external 'hostlib::Bump';
function Greeting: string; external 'hostlib::Greeting';
procedure Accumulate(var Total: Real; var Calls: Integer; X: Real);
  external 'hostlib::Accumulate';

function Apply(F: TBinary; A, B: Real): Real;
begin
  Apply := F(A, B);
end;

begin
  Writeln(Hypot(3, 4):0:3);
  P.X := 5;
  P.Y := -7;
  Mirror(P);
  Describe(P);
  Writeln(Twice(21), ' ', Twice(Twice(-3)));
  Writeln(Clamp(500, 0, 255), ' ', Clamp(-5, 0, 255), ' ', Clamp(42, 0, 255));
  V[1] := 1; V[2] := 2.5; V[3] := -4;
  Scale(V, 2);
  for I := 1 to 3 do
    Write(V[I]:6:2);
  Writeln;
  C.Count := 0;
  for I := 1 to 4 do
    Bump(C, I);
  Writeln('count ', C.Count);
  Writeln(Greeting, '!');
  Op := Hypot;
  Twice2 := Twice;
  Writeln(Op(6, 8):0:3, ' ', Apply(Hypot, 5, 12):0:3, ' ', Twice2(50));
  Acc := Accumulate;
  Total := 0;
  Calls := 0;
  Acc(Total, Calls, 1.25);
  Acc(Total, Calls, 2.5);
  Writeln('total ', Total:0:2, ' in ', Calls, ' calls');
end.
