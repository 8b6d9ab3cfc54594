{ fpc: differs - Free Pascal's Graph unit needs a display; run without ROOPL_GRAPH and without a display, the program leaves default_output.png beside itself }
program Default_Output;
{ No ROOPL_GRAPH and no display: the program runs as it would under TP (it neither fails nor
  waits), and the picture goes to the program's name with .png in the current folder. }
uses Graph;

var
  Gd, Gm: Integer;

begin
  Gd := Detect;
  InitGraph(Gd, Gm, 'C:\TP\BGI');
  Writeln('GraphResult: ', GraphResult);
  SetFillStyle(XHatchFill, LightGreen);
  Bar3D(200, 150, 440, 400, 40, TopOn);
  SetTextStyle(TriplexFont, HorizDir, 3);
  SetTextJustify(CenterText, BottomText);
  OutTextXY(320, 100, 'default output');
  CloseGraph;
  Writeln('closed');
end.
