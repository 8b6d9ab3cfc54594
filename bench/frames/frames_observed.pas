{ bench/frames: a program using the roopl unit that keeps taught locations in a
  `file of matrix`, so the matrix has TP's bytes (sixteen 6-byte reals) wherever it lives. }
program FramesObserved;

uses roopl;

var
  Taught: file of matrix;
  F: frame;

begin
  F.Create(0, 0, 0, 0, 0, 0);
  Assign(Taught, 'TAUGHT.DAT');
  F.Destroy;
end.
