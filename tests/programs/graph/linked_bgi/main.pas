{ fpc: differs - Free Pascal has no linked-in BGI objects and its Graph unit needs a display; the picture is compared with main.png }
program LinkedBgi;
{ Registers the drivers and fonts linked into the program (unit BgiDriv links BINOBJ'd .BGI
  and .CHR files) before InitGraph, as programs shipped as one .EXE did. }
uses Graph, BgiDriv;

procedure Abort(Msg: string);
begin
  Writeln(Msg, ': ', GraphErrorMsg(GraphResult));
  Halt(1);
end;

var
  Gd, Gm: Integer;

begin
  if RegisterBGIdriver(@EgaVgaDriverProc) < 0 then Abort('EGA/VGA');
  if RegisterBGIdriver(@CgaDriverProc) < 0 then Abort('CGA');
  if RegisterBGIfont(@TriplexFontProc) < 0 then Abort('Triplex');
  if RegisterBGIfont(@SmallFontProc) < 0 then Abort('Small');
  Gd := Detect;
  InitGraph(Gd, Gm, '');
  if GraphResult <> grOk then Abort('InitGraph');
  SetTextStyle(TriplexFont, HorizDir, 4);
  OutTextXY(20, 20, 'Linked in');
  SetTextStyle(SmallFont, HorizDir, 4);
  OutTextXY(20, 70, 'no .BGI or .CHR file needed');
  Writeln('GraphResult after the fonts: ', GraphResult);
  CloseGraph;
end.
