{ fpc: differs - Free Pascal's Graph unit needs a display and has other fonts; the picture is compared with fonts.png }
program Fonts;
{ A font sheet: all 256 characters of the default 8x8 font at size 2, and printable ASCII
  in each stroked font (at CharSize 2, the small font at 4, its own size), with TextHeight
  and TextWidth at the font's own size written out. }
uses Graph;

var
  Gd, Gm, F, Y: Integer;
  C: Char;
  Row: string;

begin
  Gd := VGA;
  Gm := VGAHi;
  InitGraph(Gd, Gm, '');
  if GraphResult <> grOk then
    Halt(1);
  { 16 rows of 16 characters, 2 pixels a dot }
  SetTextStyle(DefaultFont, HorizDir, 2);
  for Y := 0 to 15 do
  begin
    Row := '';
    for F := 0 to 15 do
      Row := Row + Chr(Y * 16 + F);
    SetColor(Y mod 6 + 10);
    OutTextXY(4, 4 + Y * 16, Row);
  end;
  SetTextStyle(DefaultFont, HorizDir, 1);
  Y := 262;
  for F := TriplexFont to GothicFont do
  begin
    SetTextStyle(F, HorizDir, 4);
    Writeln('font ', F, ': TextHeight ', TextHeight('M'), ', TextWidth of A..Z ',
      TextWidth('ABCDEFGHIJKLMNOPQRSTUVWXYZ'));
    if F <> SmallFont then
      SetTextStyle(F, HorizDir, 2);
    SetColor(15 - F);
    Row := '';
    for C := ' ' to 'O' do
      Row := Row + C;
    OutTextXY(4, Y, Row);
    Row := '';
    for C := 'P' to '~' do
      Row := Row + C;
    OutTextXY(4, Y + TextHeight(Row), Row);
    Inc(Y, 2 * TextHeight(Row) + 4);
  end;
  CloseGraph;
end.
