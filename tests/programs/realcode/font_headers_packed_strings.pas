{ fpc: same }
program FontHeaders;
{ A code-page font directory in the style of the DOS font tools: fixed-size
  headers whose names are space-padded arrays of Char, written to a data file,
  read back with BlockRead and listed with the string routines, which take the
  arrays as TP's packed string types }
type
  TFontName = array[1..8] of Char;
  TFontHeader = record
    Name: TFontName;
    CodePage: Word;
    Height: Byte;
  end;
const
  Fonts: array[1..3] of TFontHeader = (
    (Name: 'EGA     '; CodePage: 437; Height: 14),
    (Name: 'VGA-LAT2'; CodePage: 852; Height: 16),
    (Name: 'LCD     '; CodePage: 850; Height: 8));
var
  F: file;
  H: TFontHeader;
  I, Got: Integer;
  S, Line: string;
  Ext: string[3];

function Trimmed(T: string): string;
begin
  while (Length(T) > 0) and (T[Length(T)] = ' ') do
    Delete(T, Length(T), 1);
  Trimmed := T;
end;

begin
  Assign(F, 'FONTS.DAT');
  Rewrite(F, SizeOf(TFontHeader));
  for I := 1 to 3 do
    BlockWrite(F, Fonts[I], 1);
  Close(F);
  Reset(F, SizeOf(TFontHeader));
  I := 0;
  repeat
    BlockRead(F, H, 1, Got);
    if Got = 1 then
    begin
      Inc(I);
      S := H.Name;
      Line := Trimmed(H.Name) + '.CPI';
      Ext := H.Name;
      Write(I, ': [', S, '] ', Length(S), ' ', Line, ' ', Ext);
      if Pos('-', H.Name) > 0 then
        Write(' family ', Copy(H.Name, 1, Pos('-', H.Name) - 1));
      if H.Name = 'LCD     ' then
        Write(' (small)');
      Writeln(' cp', H.CodePage, ' h', H.Height);
    end;
  until Got = 0;
  Close(F);
  Erase(F);
  Writeln(Concat('last: ', H.Name, '.'));
end.
