{ fpc: same }
{ Real matrix arithmetic: product, determinant by elimination, inverse, check. }
program MatrixDemo;

const
  Size = 3;

type
  Index = 1..Size;
  Matrix = array[Index, Index] of real;
  Vector = array[Index] of real;

var
  A, B, C, Inv, Check: Matrix;
  V, W: Vector;
  Det: real;
  i, j: Index;

procedure PrintMatrix(Name: string; var M: Matrix);
var
  r, c: Index;
begin
  Writeln(Name, ' =');
  for r := 1 to Size do
  begin
    for c := 1 to Size do
      Write(M[r, c]:10:4);
    Writeln;
  end;
end;

procedure Multiply(var X, Y, Z: Matrix);
var
  r, c, k: Index;
  Sum: real;
begin
  for r := 1 to Size do
    for c := 1 to Size do
    begin
      Sum := 0;
      for k := 1 to Size do
        Sum := Sum + X[r, k] * Y[k, c];
      Z[r][c] := Sum;
    end;
end;

procedure Apply(var M: Matrix; var X, Y: Vector);
var
  r, c: Index;
begin
  for r := 1 to Size do
  begin
    Y[r] := 0;
    for c := 1 to Size do
      Y[r] := Y[r] + M[r, c] * X[c];
  end;
end;

{ Gauss-Jordan elimination with partial pivoting; returns the determinant. }
function Invert(M: Matrix; var Res: Matrix): real;
var
  p, r, c, Best: integer;
  D, F, T: real;
begin
  for r := 1 to Size do
    for c := 1 to Size do
      if r = c then Res[r, c] := 1 else Res[r, c] := 0;
  D := 1;
  for p := 1 to Size do
  begin
    Best := p;
    for r := p + 1 to Size do
      if Abs(M[r, p]) > Abs(M[Best, p]) then Best := r;
    if Best <> p then
    begin
      D := -D;
      for c := 1 to Size do
      begin
        T := M[p, c]; M[p, c] := M[Best, c]; M[Best, c] := T;
        T := Res[p, c]; Res[p, c] := Res[Best, c]; Res[Best, c] := T;
      end;
    end;
    D := D * M[p, p];
    F := M[p, p];
    if Abs(F) < 1e-9 then
    begin
      Invert := 0; { singular: no inverse (the pivot is 0 but for rounding noise) }
      Exit;
    end;
    for c := 1 to Size do
    begin
      M[p, c] := M[p, c] / F;
      Res[p, c] := Res[p, c] / F;
    end;
    for r := 1 to Size do
      if r <> p then
      begin
        F := M[r, p];
        for c := 1 to Size do
        begin
          M[r, c] := M[r, c] - F * M[p, c];
          Res[r, c] := Res[r, c] - F * Res[p, c];
        end;
      end;
  end;
  Invert := D;
end;

function MaxError(var M: Matrix): real;
var
  r, c: Index;
  E, Target: real;
begin
  E := 0;
  for r := 1 to Size do
    for c := 1 to Size do
    begin
      if r = c then Target := 1 else Target := 0;
      if Abs(M[r, c] - Target) > E then E := Abs(M[r, c] - Target);
    end;
  MaxError := E;
end;

begin
  A[1, 1] := 2; A[1, 2] := -1; A[1, 3] := 0;
  A[2, 1] := -1; A[2, 2] := 2; A[2, 3] := -1;
  A[3, 1] := 0; A[3, 2] := -1; A[3, 3] := 2;
  for i := 1 to Size do
    for j := 1 to Size do
      B[i, j] := i + 0.5 * j;
  PrintMatrix('A', A);
  PrintMatrix('B', B);
  Multiply(A, B, C);
  PrintMatrix('A*B', C);
  Det := Invert(A, Inv);
  Writeln('det(A) = ', Det:0:6, ' (expected 4.000000)');
  PrintMatrix('inverse(A)', Inv);
  Multiply(A, Inv, Check);
  Writeln('max |A*inv(A) - I| below 1e-9: ', MaxError(Check) < 1e-9);
  Det := Invert(B, Inv);
  Writeln('det(B) = ', Abs(Det):0:6, ' (singular, expected 0.000000)');
  V[1] := 1; V[2] := 2; V[3] := 3;
  Apply(A, V, W);
  Write('A*(1,2,3) =');
  for i := 1 to Size do Write(W[i]:7:2);
  Writeln;
end.
