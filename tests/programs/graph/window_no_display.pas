{ fpc: differs - Free Pascal's Graph unit needs a display; here ROOPL_GRAPH=window has none: one line on standard error and the program goes on }
program Window_No_Display;
uses Graph;

var
  Gd, Gm: Integer;

begin
  Gd := Detect;
  InitGraph(Gd, Gm, '');
  Writeln('GraphResult: ', GraphResult);
  Circle(100, 100, 50);
  Writeln('GetPixel on the circle: ', GetPixel(150, 100));
  CloseGraph;
  Writeln('closed');
end.
