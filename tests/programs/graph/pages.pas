{ fpc: differs - Free Pascal's Graph unit needs a display; the picture is compared with pages.png }
program Pages;
{ Page flipping in VGA's 640x350 mode, as animations of the time did it: each frame is drawn
  on the page not shown, then shown. The picture kept at CloseGraph is the visible page,
  frame 9's, and the other page still holds frame 8 (checked with GetPixel). }
uses Graph;

var
  Gd, Gm, Frame, Page: Integer;

begin
  Gd := VGA;
  Gm := VGAMed;
  InitGraph(Gd, Gm, '');
  Page := 0;
  for Frame := 0 to 9 do
  begin
    Page := 1 - Page;
    SetActivePage(Page);
    ClearDevice;
    SetColor(Frame + 1);
    SetFillStyle(SolidFill, Frame + 1);
    FillEllipse(50 + Frame * 60, 175, 25, 25);
    OutTextXY(10, 10, 'frame ' + Chr(Ord('0') + Frame));
    SetVisualPage(Page);
  end;
  SetActivePage(1 - Page);
  Writeln('the hidden page shows frame 8: ', GetPixel(530, 175) = 9);
  SetActivePage(Page);
  Writeln('the visible page shows frame 9: ', GetPixel(590, 175) = 10);
  CloseGraph;
end.
