{ fpc: differs - FPC's Crt would wait for the terminal forever }
{ A key loop that can only end with the right key, run on an empty input: ReadKey gives #26
  at the end of the input, again and again. Such a program can never get its key, so it is
  stopped with a message on standard error (exit status 100) after 100 reads at the end, with
  what it wrote before kept. }
program KeySpin;

uses Crt;

var
  Ch: Char;

begin
  Writeln('Q quits');
  repeat
    Ch := UpCase(ReadKey);
  until Ch = 'Q';
  Writeln('never reached');
end.
