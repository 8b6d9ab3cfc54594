{ fpc: same }
{ EVENTS.PAS - a timer event list for a small process-control program: each
  event record holds its handler as a procedural field.  Handlers are
  installed from a table of untyped pointers ("@Ev.Handler := Addrs[K]"),
  an empty slot is "@Handler = nil", and the dispatcher compares handlers
  by address to count how often each ran. }
program Events;

type
  Handler = procedure(Tick: integer);
  Event = record
    Name: string[8];
    Every: integer;
    Handler: Handler;
  end;

const
  NEvents = 5;

var
  List: array[1..NEvents] of Event;
  Addrs: array[1..3] of Pointer;
  Runs: array[1..3] of integer;
  Tick, K, J: integer;
  Level: integer;

procedure Pump(Tick: integer); far;
begin
  Dec(Level, 3);
  Writeln(Tick: 4, '  pump: level ', Level);
end;

procedure Heater(Tick: integer); far;
begin
  Inc(Level, 2);
  Writeln(Tick: 4, '  heater: level ', Level);
end;

procedure Alarm(Tick: integer); far;
begin
  if Level < 95 then Writeln(Tick: 4, '  alarm: level low (', Level, ')');
end;

procedure Define(N: integer; const AName: string; AEvery, Slot: integer);
begin
  List[N].Name := AName;
  List[N].Every := AEvery;
  if Slot = 0 then @List[N].Handler := nil
  else @List[N].Handler := Addrs[Slot];
end;

begin
  Addrs[1] := @Pump; Addrs[2] := @Heater; Addrs[3] := @Alarm;
  Define(1, 'pump', 3, 1);
  Define(2, 'heater', 2, 2);
  Define(3, 'spare', 1, 0);
  Define(4, 'alarm', 5, 3);
  Define(5, 'pump2', 7, 1);
  Level := 100;
  for K := 1 to 3 do Runs[K] := 0;
  for Tick := 1 to 14 do
    for K := 1 to NEvents do
      with List[K] do
        if (Tick mod Every = 0) and (@Handler <> nil) then
        begin
          Handler(Tick);
          for J := 1 to 3 do
            if @Handler = Addrs[J] then Inc(Runs[J]);
        end;
  Writeln('pump ran ', Runs[1], ', heater ', Runs[2], ', alarm ', Runs[3]);
  for K := 1 to NEvents do
    if @List[K].Handler = nil then Writeln(List[K].Name, ' has no handler');
end.
