{ fpc: same }
program UnitLongName;
{ A unit whose name is longer than DOS's eight characters lives in a file named by its first
  eight, as TP looked for it: uses KeyboardHelpers reads KEYBOARD.PAS. }
uses KeyboardHelpers;
begin
  Writeln(Shout('press any key'));
end.
