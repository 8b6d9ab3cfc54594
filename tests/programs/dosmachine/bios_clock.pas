{ fpc: differs - the BIOS data area at $40:$6C; FPC on Unix has no real-mode memory }
{ A clock from the BIOS tick count, the way programs read the time without DOS: the longint at
  $40:$6C counts the timer's ticks since midnight, 18.2 of them a second (1573040 a day). The
  program reads it both through MemL and through an `absolute` variable, turns it into hours,
  minutes and seconds, compares that with Dos's GetTime, and waits for ticks in a busy loop
  as a DOS program waited for the next tick. }
program BiosClock;

uses Dos;

const
  TicksPerDay = 1573040;

var
  BiosTicks: Longint absolute $0040:$006C;
  Start, T, Elapsed: Longint;
  H, M, S, S100: Word;
  Secs, DosSecs, Diff: Longint;
  Waits: Longint;

function TwoDigits(N: Longint): string;
var
  S: string[2];
begin
  Str(N: 2, S);
  if S[1] = ' ' then
    S[1] := '0';
  TwoDigits := S;
end;

begin
  T := MemL[$0040:$006C];
  Writeln('ticks through MemL and absolute agree: ', Abs(BiosTicks - T) <= 1);
  Writeln('ticks within a day: ', (T >= 0) and (T < TicksPerDay));
  { hours, minutes, seconds from the ticks }
  Secs := Round(T / 18.2065);
  GetTime(H, M, S, S100);
  DosSecs := Longint(H) * 3600 + Longint(M) * 60 + S;
  Diff := Abs(DosSecs - Secs);
  if Diff > 43200 then
    Diff := 86400 - Diff; { just past midnight }
  Writeln('BIOS clock agrees with GetTime: ', Diff <= 2);
  if Diff > 2 then
    Writeln('  BIOS ', TwoDigits(Secs div 3600), ':', TwoDigits(Secs div 60 mod 60), ':',
      TwoDigits(Secs mod 60), ', DOS ', TwoDigits(H), ':', TwoDigits(M), ':', TwoDigits(S));
  { wait for 9 ticks, half a second, in a busy loop }
  GetTime(H, M, S, S100);
  DosSecs := ((Longint(H) * 60 + M) * 60 + S) * 100 + S100;
  Start := BiosTicks;
  Waits := 0;
  repeat
    T := BiosTicks;
    Elapsed := T - Start;
    if Elapsed < 0 then
      Inc(Elapsed, TicksPerDay);
    Inc(Waits);
  until Elapsed >= 9;
  GetTime(H, M, S, S100);
  Diff := ((Longint(H) * 60 + M) * 60 + S) * 100 + S100 - DosSecs;
  if Diff < 0 then
    Inc(Diff, 8640000);
  Writeln('9 ticks took at least 0.4 s: ', Diff >= 40, ', polling more than once: ', Waits > 1);
  { the midnight flag stays clear within a run }
  Writeln('midnight flag: ', Mem[$40:$70]);
end.
