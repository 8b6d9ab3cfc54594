{ fpc: differs - Free Pascal's Graph unit needs a display; the pictures are compared with slideshow-1.png, slideshow-2.png and slideshow.png }
program SlideShow;
{ Three slides, each shown until a key is pressed: with ROOPL_GRAPH=slideshow.png every wait
  leaves a numbered picture (slideshow-1.png, slideshow-2.png) and CloseGraph the last one
  (slideshow.png). The third wait comes after nothing new was drawn, so it leaves none. }
uses Crt, Graph;

var
  Gd, Gm: Integer;
  Key: Char;
  Name: string;

procedure Slide(Title: string; Colour: Word);
begin
  ClearDevice;
  SetColor(Colour);
  Rectangle(20, 20, GetMaxX - 20, GetMaxY - 20);
  SetTextJustify(CenterText, CenterText);
  SetTextStyle(SansSerifFont, HorizDir, 6);
  OutTextXY(GetMaxX div 2, GetMaxY div 2, Title);
end;

begin
  Gd := Detect;
  InitGraph(Gd, Gm, '');
  Slide('One', Yellow);
  Key := ReadKey;
  Slide('Two', LightCyan);
  Readln(Name);
  Key := ReadKey;
  Slide('Three: ' + Name, LightRed);
  CloseGraph;
  Writeln('key ', Key, ', name ', Name);
end.
