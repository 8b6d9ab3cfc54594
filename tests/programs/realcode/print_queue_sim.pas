{ fpc: differs - Free Pascal's Objects declares Compare with its 32-bit Sw_Integer result, so TP's Integer override does not compile there }
program PrintQueueSim;
{ A discrete-event simulation of an office print server, written with Turbo Vision
  collections: the pending events sit in a TSortedCollection ordered by time (Duplicates
  on, the event of a tie's later Insert comes first, as TP's Search puts it), the print
  jobs wait in a plain TCollection used as a FIFO queue, and Free takes each event out of
  the agenda once it is handled. The arrivals come from the program's own little random
  number generator, so every run is the same. }

uses Objects;

type
  TEventKind = (Arrive, Finish);

  PEvent = ^TEvent;
  TEvent = object(TObject)
    Time: Longint;
    Kind: TEventKind;
    Job: Integer;
    Pages: Integer;
    constructor Init(ATime: Longint; AKind: TEventKind; AJob, APages: Integer);
  end;

  PAgenda = ^TAgenda;
  TAgenda = object(TSortedCollection)
    function Compare(Key1, Key2: Pointer): Integer; virtual;
  end;

constructor TEvent.Init(ATime: Longint; AKind: TEventKind; AJob, APages: Integer);
begin
  inherited Init;
  Time := ATime;
  Kind := AKind;
  Job := AJob;
  Pages := APages;
end;

function TAgenda.Compare(Key1, Key2: Pointer): Integer;
begin
  if PEvent(Key1)^.Time < PEvent(Key2)^.Time then Compare := -1
  else if PEvent(Key1)^.Time > PEvent(Key2)^.Time then Compare := 1
  else Compare := 0;
end;

const
  SecondsPerPage = 4;
  Jobs = 12;

var
  Agenda: TAgenda;
  Waiting: TCollection;
  Busy: Boolean;
  Now, IdleSince, IdleTotal, WaitTotal: Longint;
  Longest: Integer;
  Arrived: array[1..Jobs] of Longint;

procedure StartNext;
var
  E: PEvent;
begin
  if Waiting.Count = 0 then
  begin
    Busy := False;
    IdleSince := Now;
    Exit;
  end;
  E := Waiting.At(0);
  Waiting.AtDelete(0);
  Busy := True;
  Inc(WaitTotal, Now - Arrived[E^.Job]);
  Writeln(Now:6, '  start job ', E^.Job:2, ' (', E^.Pages, ' pages, waited ',
    Now - Arrived[E^.Job], 's)');
  Agenda.Insert(New(PEvent, Init(Now + Longint(E^.Pages) * SecondsPerPage, Finish, E^.Job,
    E^.Pages)));
  Dispose(E, Done);
end;

var
  Seed: Longint;

function Rnd(N: Integer): Integer;
begin
  Seed := (Seed * 25173 + 13849) mod 65536;
  Rnd := Seed mod N;
end;

var
  I: Integer;
  T: Longint;
  E: PEvent;

begin
  Seed := 1992;
  Agenda.Init(20, 10);
  Agenda.Duplicates := True;
  Waiting.Init(10, 10);
  T := 0;
  for I := 1 to Jobs do
  begin
    Inc(T, Rnd(40));
    Agenda.Insert(New(PEvent, Init(T, Arrive, I, 1 + Rnd(12))));
  end;
  Busy := False;
  IdleSince := 0;
  IdleTotal := 0;
  WaitTotal := 0;
  Longest := 0;
  while Agenda.Count > 0 do
  begin
    E := Agenda.At(0);
    Now := E^.Time;
    case E^.Kind of
      Arrive:
        begin
          Arrived[E^.Job] := Now;
          Writeln(Now:6, '  job ', E^.Job:2, ' arrives, ', E^.Pages, ' pages');
          Waiting.Insert(New(PEvent, Init(Now, Arrive, E^.Job, E^.Pages)));
          if Waiting.Count > Longest then
            Longest := Waiting.Count;
          if not Busy then
          begin
            Inc(IdleTotal, Now - IdleSince);
            StartNext;
          end;
        end;
      Finish:
        begin
          Writeln(Now:6, '  job ', E^.Job:2, ' printed');
          StartNext;
        end;
    end;
    Agenda.Free(E);
  end;
  Writeln('all done at ', Now, 's; printer idle ', IdleTotal, 's; ',
    'average wait ', WaitTotal div Jobs, 's; longest queue ', Longest);
  Waiting.Done;
  Agenda.Done;
end.
