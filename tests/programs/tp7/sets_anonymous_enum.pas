{ fpc: same }
{ Sets of an enumeration declared in the set type itself, as GREP-like tools declared their
  option flags: the enumeration's constants are usable everywhere. }
program SetsAnonymousEnum;

type
  TFlags = set of (SingleLine, MultiLine, NoCase);

var
  Flags: TFlags;
  Modes: set of (ForRead, ForWrite, ForAppend);

procedure Show(F: TFlags);
begin
  Write('flags:');
  if SingleLine in F then Write(' single-line');
  if MultiLine in F then Write(' multi-line');
  if NoCase in F then Write(' ignore-case');
  Writeln;
end;

begin
  Flags := [];
  Include(Flags, NoCase);
  Show(Flags);
  Flags := Flags + [SingleLine];
  Show(Flags);
  Exclude(Flags, NoCase);
  Show(Flags);
  Modes := [ForRead, ForAppend];
  Writeln(ForWrite in Modes, ' ', ForAppend in Modes, ' ', Ord(ForAppend));
end.
