{ The drivers and fonts of a program that needs no .BGI or .CHR file beside it, the way TP 7's
  BGILINK example builds them: BINOBJ turned each file into an object file, linked here. }
unit BgiDriv;

interface

procedure EgaVgaDriverProc;
procedure CgaDriverProc;
procedure TriplexFontProc;
procedure SmallFontProc;

implementation

procedure EgaVgaDriverProc; external;
{$L EGAVGA.OBJ }

procedure CgaDriverProc; external;
{$L CGA.OBJ }

procedure TriplexFontProc; external;
{$L TRIP.OBJ }

procedure SmallFontProc; external;
{$L LITT.OBJ }

end.
