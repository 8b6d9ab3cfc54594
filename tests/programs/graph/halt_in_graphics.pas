{ fpc: differs - Free Pascal's Graph unit needs a display; a program that halts in graphics mode leaves its picture (halt_in_graphics.png) }
program Halt_In_Graphics;
uses Graph;

var
  Gd, Gm: Integer;

begin
  Gd := Detect;
  InitGraph(Gd, Gm, '');
  SetColor(LightRed);
  Rectangle(10, 10, 100, 60);
  OutTextXY(20, 30, 'Halt(3)');
  Writeln('halting in graphics mode');
  Halt(3);
end.
