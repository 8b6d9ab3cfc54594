{ fpc: same }
{ Every routine of TP 7's Strings unit on buffers, as the manual describes them. }
program StringsRoutines;

uses Strings;

var
  A: array[0..63] of Char;
  B: array[0..15] of Char;
  P, Q: PChar;
  S: string;
  I: Integer;

procedure Sign(const Title: string; N: Integer);
begin
  Write(Title, ': ');
  if N < 0 then Writeln('less')
  else if N > 0 then Writeln('greater')
  else Writeln('equal');
end;

begin
  { length, end, copying }
  StrCopy(A, 'Turbo');
  Writeln('StrCopy: ', A, ' StrLen = ', StrLen(A));
  P := StrEnd(A);
  Writeln('StrEnd - A = ', P - A, ', StrEnd^ = #', Ord(P^));
  P := StrECopy(StrECopy(A, 'Borland '), 'Pascal');
  Writeln('StrECopy twice: ', A, ', end at ', P - A);
  StrLCopy(B, 'a string too long for B', 8);
  Writeln('StrLCopy 8: ', B, ' (', StrLen(B), ')');
  StrPCopy(B, 'from ' + 'string');
  Writeln('StrPCopy: ', B);
  S := StrPas(A);
  Writeln('StrPas: ', S, ' (Length ', Length(S), ')');

  { appending: StrLCat's MaxLen counts the whole result }
  StrCopy(B, 'abc');
  StrCat(B, 'def');
  Writeln('StrCat: ', B);
  StrLCat(B, '0123456789', 10);
  Writeln('StrLCat 10: ', B, ' (', StrLen(B), ')');
  StrLCat(B, 'xyz', 5);
  Writeln('StrLCat 5 (already longer): ', B);

  { StrMove moves exactly Count characters, also within one buffer }
  StrCopy(A, 'abcdefgh');
  StrMove(A + 2, A, 4);
  Writeln('StrMove overlapping: ', A);
  StrMove(A, 'XY', 2);
  Writeln('StrMove 2: ', A);

  { comparing }
  Sign('StrComp abc abd', StrComp('abc', 'abd'));
  Sign('StrComp abc ab', StrComp('abc', 'ab'));
  Sign('StrComp same', StrComp('same', 'same'));
  Sign('StrIComp HELLO hello', StrIComp('HELLO', 'hello'));
  Sign('StrIComp apple Banana', StrIComp('apple', 'Banana'));
  Sign('StrLComp 3 abcX abcY', StrLComp('abcX', 'abcY', 3));
  Sign('StrLComp 4 abcX abcY', StrLComp('abcX', 'abcY', 4));
  Sign('StrLIComp 5 TURBOx turboY', StrLIComp('TURBOx', 'turboY', 5));

  { searching }
  StrCopy(A, 'C:\TP\BIN\TURBO.EXE');
  P := StrScan(A, '\');
  Writeln('StrScan \: ', P);
  P := StrRScan(A, '\');
  Writeln('StrRScan \: ', P + 1);
  Writeln('StrScan #0 = StrEnd: ', StrScan(A, #0) = StrEnd(A));
  Writeln('StrScan Z: ', StrScan(A, 'Z') = nil);
  P := StrPos(A, 'BIN');
  Writeln('StrPos BIN: ', P, ' at ', P - A);
  Writeln('StrPos XYZ: ', StrPos(A, 'XYZ') = nil);

  { case }
  StrCopy(A, 'Mixed Case 123');
  Writeln('StrUpper: ', StrUpper(A));
  Writeln('StrLower: ', StrLower(A));

  { the heap }
  P := StrNew('a copy on the heap');
  Writeln('StrNew: ', P, ' (', StrLen(P), ')');
  Q := StrNew(P);
  StrDispose(P);
  Writeln('copy of the copy: ', Q);
  StrDispose(Q);
  Writeln('StrNew of an empty string: ', StrNew('') = nil);

  { counting words by scanning for blanks }
  StrCopy(A, 'one two three four');
  I := 1;
  P := StrScan(A, ' ');
  while P <> nil do
  begin
    Inc(I);
    P := StrScan(P + 1, ' ');
  end;
  Writeln('words: ', I);
end.
