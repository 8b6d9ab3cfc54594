{ fpc: differs - TP's message for the stack overflow; FPC prints an address and a backtrace }
{ A procedure whose last act is to call itself, with no way out: TP made every call, so it
  ended in error 202 like any unbounded recursion, and so does the translation (the C++
  compiler is told not to turn such calls into jumps). Two nested procedures calling each
  other end the same way. }
program TailRecursion;

var
  Steps: Longint;

procedure Walk(N: Longint);
begin
  Steps := N;
  Walk(N + 1);
end;

procedure Outer;
  procedure Pong(N: Integer); forward;
  procedure Ping(N: Integer);
  begin
    Pong(N + 1);
  end;
  procedure Pong(N: Integer);
  begin
    Ping(N + 1);
  end;
begin
  Ping(0);
end;

begin
  Writeln('walking');
  if ParamCount > 0 then
    Outer
  else
    Walk(1);
end.
