{ bench/frames: a program using the roopl unit that never sees a matrix's bytes (the usual
  case: frames composed, printed, sent to the robot). roopc translates the unit for it with
  the matrix held as doubles rounded to the 6-byte real (docs/codegen.md, "Data layout"). }
program FramesHeld;

uses roopl;

var
  F: frame;

begin
  F.Create(0, 0, 0, 0, 0, 0);
  F.Destroy;
end.
