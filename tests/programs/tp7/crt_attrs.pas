{ fpc: differs - Free Pascal's Crt on Unix keeps its own screen state and TextAttr start }
{ The Crt unit's state without a screen: the classic `Assign(Output, ''); Rewrite(Output)`
  gives the program back DOS's standard output after `uses Crt`, so what it prints can be
  redirected. TextColor, TextBackground, HighVideo and LowVideo change TextAttr as TP's Crt
  does (foreground in bits 0..3, background 4..6, blink 7); Window sets WindMin and WindMax
  (column - 1 in the low byte, row - 1 in the high byte); KeyPressed is true at the end of a
  redirected input (here there is none). }
program CrtAttrs;

uses Crt;

procedure Show(const What: string);
begin
  Writeln(What: 24, ': TextAttr = ', TextAttr, ' fg ', TextAttr and 15, ' bg ',
    (TextAttr shr 4) and 7, ' blink ', TextAttr and Blink <> 0);
end;

begin
  Assign(Output, '');
  Rewrite(Output);
  TextColor(Yellow);
  TextBackground(Blue);
  Show('Yellow on Blue');
  TextColor(Red + Blink);
  Show('blinking Red');
  TextColor(LightGray);
  HighVideo;
  Show('HighVideo of LightGray');
  LowVideo;
  Show('LowVideo');
  TextBackground(LightCyan);
  Show('background LightCyan');
  TextAttr := $4F;
  Show('TextAttr := $4F');
  Window(10, 5, 70, 20);
  Writeln('WindMin = ', WindMin, ' (', Lo(WindMin), ', ', Hi(WindMin), ')');
  Writeln('WindMax = ', WindMax, ' (', Lo(WindMax), ', ', Hi(WindMax), ')');
  Window(1, 1, 80, 25);
  Writeln('full screen: ', WindMin, ' ', WindMax);
  Writeln('KeyPressed: ', KeyPressed);
  Writeln('colours: ', Black, ' ', Brown, ' ', DarkGray, ' ', White, ' modes: ', BW80, ' ',
    CO80, ' ', Mono, ' ', C80);
end.
