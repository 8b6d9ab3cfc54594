{ fpc: differs - interrupt procedures on the DOS machine's timer; FPC on Unix has no int $1C }
{ A timer-interrupt counter: the user timer vector $1C (called 18.2 times a second by the
  BIOS's int $08) is hooked with an interrupt procedure that counts, the old vector saved with
  GetIntVec and put back with SetIntVec at the end, as every program that hooked the timer
  did. The main program waits in a busy loop on the counter its handler increments, then
  compares the count with the BIOS tick count at $40:$6C, and checks that the handler no
  longer runs once the old vector is back. }
program TimerCounter;

uses Dos, Crt;

var
  OldTimer: Pointer;
  Counter: Longint;
  Before, After, Seen: Longint;
  BiosTicks: Longint absolute $40:$6C;

{$F+}
procedure TimerTick; interrupt;
begin
  Inc(Counter);
end;
{$F-}

begin
  GetIntVec($1C, OldTimer);
  Writeln('the old vector points into the ROM BIOS: ', MemW[0:$1C * 4 + 2] = $F000);
  Counter := 0;
  SetIntVec($1C, @TimerTick);
  Before := BiosTicks;
  repeat
    { busy: the interrupt procedure counts meanwhile }
  until Counter >= 6;
  After := BiosTicks;
  Writeln('six ticks counted while the BIOS clock went on: ', After - Before >= 5);
  Writeln('the vector holds the handler: ', MemW[0:$1C * 4 + 2] = CSeg);
  Seen := Counter;
  Delay(300);
  Writeln('Delay(300) let the timer run: ', Counter - Seen >= 3);
  SetIntVec($1C, OldTimer);
  Writeln('restored: ', MemW[0:$1C * 4 + 2] = $F000);
  Seen := Counter;
  Delay(200);
  Writeln('after restoring the vector the count stays: ', Counter = Seen);
end.
