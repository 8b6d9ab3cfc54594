{ fpc: differs - FPC's Crt waits for the terminal; here the input is redirected and at its end }
{ "Press any key" and a name prompt with nothing on standard input (the test runs with
  /dev/null): at the end of a redirected input a key is always pressed, and it is Ctrl-Z, so
  the wait ends; Readln at the end of the input reads an empty line and Eof is true, as TP's
  Readln at the end of a file. }
program KeyWait;

uses Crt;

var
  Ch: Char;
  Name: string;

begin
  Writeln('Press any key to start');
  repeat
  until KeyPressed;
  Ch := ReadKey;
  Writeln('key #', Ord(Ch));
  Write('Your name: ');
  Readln(Name);
  Writeln;
  Writeln('name "', Name, '", end of input: ', Eof);
  Writeln('done');
end.
