{ fpc: differs - direct video at $B800 and the DOS machine's screen; FPC on Unix has no video memory }
{ A pull-down menu as 1990s programs drew it: a frame of double lines written straight into
  video memory through `absolute $B800:0`, the items written with Crt (GotoXY, Write,
  TextAttr), the bar that marks the chosen item made by rewriting the attribute bytes in
  video memory, and the item under the bar read back from the screen: the characters Crt
  wrote. The screen's rows are copied out first (what the program prints lands on the same
  screen and scrolls it), then printed after `Assign(Output, ''); Rewrite(Output)` gives the
  standard output back to DOS (the text Crt wrote reaches a redirected standard
  output here too, so the first line of the expected output, the items as one line, is this
  runtime's and not TP's, which showed them on the screen only: runtime/README.md). }
program VideoMenu;

uses Crt;

type
  TCell = record
    Ch: Char;
    Attr: Byte;
  end;
  TScreen = array[1..25, 1..80] of TCell;

const
  Items: array[1..4] of string[12] = ('Open file', 'Save file', 'Print', 'Quit');
  Left = 30; Top = 5; Width = 18;
  Normal = $1F;     { white on blue }
  Bar = $70;        { black on light grey }

var
  Screen: TScreen absolute $B800:$0000;
  I, Chosen: Integer;
  Rows: array[0..5] of string[40];
  Under: string;
  Corner, CornerAttr, TextAt1, TextAt2, TextAttrAt, CurX, CurY, BiosX, BiosY: Byte;

procedure PutChar(X, Y: Integer; C: Char; A: Byte);
begin
  Screen[Y, X].Ch := C;
  Screen[Y, X].Attr := A;
end;

procedure Frame(X1, Y1, X2, Y2: Integer; A: Byte);
var
  X, Y: Integer;
begin
  for X := X1 + 1 to X2 - 1 do
  begin
    PutChar(X, Y1, #205, A);
    PutChar(X, Y2, #205, A);
  end;
  for Y := Y1 + 1 to Y2 - 1 do
  begin
    PutChar(X1, Y, #186, A);
    PutChar(X2, Y, #186, A);
    for X := X1 + 1 to X2 - 1 do
      PutChar(X, Y, ' ', A);
  end;
  PutChar(X1, Y1, #201, A);
  PutChar(X2, Y1, #187, A);
  PutChar(X1, Y2, #200, A);
  PutChar(X2, Y2, #188, A);
end;

procedure MarkBar(Item: Integer; A: Byte);
var
  X: Integer;
begin
  for X := Left + 1 to Left + Width - 1 do
    Screen[Top + Item, X].Attr := A;
end;

function ItemUnderBar: string;
var
  S: string;
  X: Integer;
begin
  S := '';
  X := Left + 2;
  while (X < Left + Width) and (Screen[Top + Chosen, X].Attr = Bar) do
  begin
    S := S + Screen[Top + Chosen, X].Ch;
    Inc(X);
  end;
  while (Length(S) > 0) and (S[Length(S)] = ' ') do
    Dec(S[0]);
  ItemUnderBar := S;
end;

function RowText(Y: Integer): string;
var
  X: Integer;
  Line: string;
begin
  Line := '';
  for X := Left to Left + Width do
    case Screen[Y, X].Ch of
      #205: Line := Line + '=';
      #186: Line := Line + '|';
      #201, #187, #200, #188: Line := Line + '+';
    else
      Line := Line + Screen[Y, X].Ch;
    end;
  RowText := Line;
end;

begin
  TextBackground(Black);
  ClrScr;
  Frame(Left, Top, Left + Width, Top + 5, Normal);
  TextAttr := Normal;
  for I := 1 to 4 do
  begin
    GotoXY(Left + 2, Top + I);
    Write(Items[I]);
  end;
  Chosen := 3;
  MarkBar(Chosen, Bar);
  GotoXY(1, 20);
  { read everything back before printing moves the screen }
  Under := ItemUnderBar;
  Corner := Ord(Screen[Top, Left].Ch);
  CornerAttr := Screen[Top, Left].Attr;
  TextAt1 := Ord(Screen[Top + 1, Left + 2].Ch);
  TextAt2 := Ord(Screen[Top + 1, Left + 3].Ch);
  TextAttrAt := Screen[Top + 1, Left + 2].Attr;
  CurX := WhereX;
  CurY := WhereY;
  BiosX := Mem[$40:$50] + 1;
  BiosY := Mem[$40:$51] + 1;
  for I := 0 to 5 do
    Rows[I] := RowText(Top + I);
  Assign(Output, '');
  Rewrite(Output);
  Writeln;
  Writeln('under the bar: ', Under);
  Writeln('frame corner: ', Corner, ' in attribute ', CornerAttr);
  Writeln('Crt''s text: "', Chr(TextAt1), Chr(TextAt2), '" in attribute ', TextAttrAt);
  Writeln('cursor: ', CurX, ',', CurY, ' = BIOS ', BiosX, ',', BiosY);
  for I := 0 to 5 do
    Writeln(Top + I: 2, ' ', Rows[I]);
end.
