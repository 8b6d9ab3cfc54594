{ fpc: differs - Free Pascal's StrComp family returns -1, 0 or 1 and its StrPos finds an empty string; TP 7's return the difference of the first two characters that differ, and nil }
{ The exact results of TP 7's Strings routines where programs print them or rely on them:
  StrComp & co. give the difference of the first two characters that differ (as unsigned
  codes, the #0 of the shorter string included), StrIComp/StrLIComp after UpCase of both,
  StrPos of an empty string is nil, StrLCat never lets the result pass MaxLen. }
program StringsTPResults;

uses Strings;

var
  A: array[0..31] of Char;

begin
  Writeln(StrComp('abc', 'abd'), ' ', StrComp('b', 'a'), ' ', StrComp('ab', 'abc'), ' ',
    StrComp('abc', 'ab'), ' ', StrComp('', ''));
  Writeln(StrComp(#200, 'a'), ' ', StrComp('a', #200));
  Writeln(StrIComp('apple', 'BANANA'), ' ', StrIComp('Zebra', 'zebra'), ' ',
    StrLIComp('ABCDEF', 'abcxyz', 3), ' ', StrLIComp('ABCDEF', 'abcxyz', 4));
  Writeln(StrLComp('abc', 'abd', 0), ' ', StrLComp('abc', 'abd', 3));
  StrCopy(A, 'some text');
  Writeln(StrPos(A, '') = nil, ' ', StrPos('', 'x') = nil, ' ', StrPos(A, 'text') - A);
  StrCopy(A, '12345');
  StrLCat(A, 'abcdef', 3);
  Writeln(A);
  StrLCat(A, 'abcdef', 8);
  Writeln(A);
end.
