{ fpc: differs - TP's message for the stack overflow; FPC prints an address and a backtrace }
{ Unbounded recursion (the base case was forgotten) ends in run-time error 202, stack overflow,
  as TP's stack check (S+, its default) reported it, here at the heading of the routine that
  ran out of stack; the lines written before, also the partial one, are kept. }
program DeepRecursion;

var
  Deepest: Longint;

function CountDown(N: Longint): Longint;
var
  Frame: array[1..32] of Longint; { a little room per call, as locals take }
begin
  Frame[1] := N;
  if N > Deepest then
    Deepest := N;
  { the missing `if N = 0 then CountDown := 0 else` }
  CountDown := CountDown(N + 1) + Frame[1];
end;

begin
  Writeln('Counting down from 10...');
  Write('partial line: ');
  Writeln(CountDown(10));
  Writeln('never reached');
end.
