{ fpc: differs - TP's TStreamRec holds VmtLink as a word (Ofs(TypeOf(T)^)); Free Pascal's holds a pointer, so the registration records do not compile there }
program TodoManager;
{ A command-driven to-do list of the early nineties: commands come from standard input
  (ADD priority text, DONE n, LIST, PURGE, SAVE, LOAD, QUIT); the tasks are registered
  stream objects in a TCollection kept on disk in TODO.LST with a TBufStream. PURGE frees
  the finished tasks with FreeItem and packs the list. }

uses Objects;

type
  PTask = ^TTask;
  TTask = object(TObject)
    Priority: Byte;
    Finished: Boolean;
    Text: PString;
    constructor Init(APriority: Byte; AText: String);
    constructor Load(var S: TStream);
    procedure Store(var S: TStream);
    destructor Done; virtual;
  end;

const
  RTask: TStreamRec = (
    ObjType: 4711;
    VmtLink: Ofs(TypeOf(TTask)^);
    Load: @TTask.Load;
    Store: @TTask.Store);

constructor TTask.Init(APriority: Byte; AText: String);
begin
  inherited Init;
  Priority := APriority;
  Text := NewStr(AText);
end;

constructor TTask.Load(var S: TStream);
begin
  S.Read(Priority, 1);
  S.Read(Finished, 1);
  Text := S.ReadStr;
end;

procedure TTask.Store(var S: TStream);
begin
  S.Write(Priority, 1);
  S.Write(Finished, 1);
  S.WriteStr(Text);
end;

destructor TTask.Done;
begin
  DisposeStr(Text);
  inherited Done;
end;

var
  Tasks: PCollection;

procedure List;
var
  N, Open: Integer;

  procedure ShowTask(T: PTask); far;
  begin
    Inc(N);
    Write(N:3, ' [');
    if T^.Finished then Write('x') else
    begin
      Write(' ');
      Inc(Open);
    end;
    Writeln('] (', T^.Priority, ') ', T^.Text^);
  end;

begin
  N := 0;
  Open := 0;
  Tasks^.ForEach(@ShowTask);
  Writeln('    ', Open, ' open of ', N);
end;

procedure Add(const Args: String);
var
  P, Code: Integer;
  Pri: Byte;
begin
  P := Pos(' ', Args);
  Val(Copy(Args, 1, P - 1), Pri, Code);
  if (P = 0) or (Code <> 0) then
    Writeln('?? ADD needs a priority and a text')
  else
    Tasks^.Insert(New(PTask, Init(Pri, Copy(Args, P + 1, 255))));
end;

procedure Finish(const Args: String);
var
  N, Code: Integer;
begin
  Val(Args, N, Code);
  if (Code <> 0) or (N < 1) or (N > Tasks^.Count) then
    Writeln('?? no task ', Args)
  else
    PTask(Tasks^.At(N - 1))^.Finished := True;
end;

procedure Purge;
var
  I, Freed: Integer;
  T: PTask;
begin
  Freed := 0;
  for I := 0 to Tasks^.Count - 1 do
  begin
    T := Tasks^.At(I);
    if T^.Finished then
    begin
      Tasks^.FreeItem(T);
      Tasks^.AtPut(I, nil);
      Inc(Freed);
    end;
  end;
  Tasks^.Pack;
  Writeln(Freed, ' finished task(s) removed');
end;

procedure Save;
var
  S: TBufStream;
begin
  S.Init('TODO.LST', stCreate, 512);
  S.Put(Tasks);
  Writeln('saved ', Tasks^.Count, ' task(s), ', S.GetSize, ' bytes');
  S.Done;
end;

procedure Load;
var
  S: TBufStream;
  P: PCollection;
begin
  S.Init('TODO.LST', stOpenRead, 512);
  if S.Status <> stOk then
    Writeln('?? cannot read TODO.LST')
  else
  begin
    P := PCollection(S.Get);
    if P <> nil then
    begin
      Dispose(Tasks, Done);
      Tasks := P;
      Writeln('loaded ', Tasks^.Count, ' task(s)');
    end;
  end;
  S.Done;
end;

var
  Line, Cmd, Args: String;
  I: Integer;

begin
  RegisterObjects;
  RegisterType(RTask);
  Tasks := New(PCollection, Init(10, 10));
  repeat
    if Eof then
      Line := 'QUIT'
    else
      Readln(Line);
    I := Pos(' ', Line);
    if I = 0 then
    begin
      Cmd := Line;
      Args := '';
    end
    else
    begin
      Cmd := Copy(Line, 1, I - 1);
      Args := Copy(Line, I + 1, 255);
    end;
    for I := 1 to Length(Cmd) do
      Cmd[I] := UpCase(Cmd[I]);
    Writeln('> ', Line);
    if Cmd = 'ADD' then Add(Args)
    else if Cmd = 'DONE' then Finish(Args)
    else if Cmd = 'LIST' then List
    else if Cmd = 'PURGE' then Purge
    else if Cmd = 'SAVE' then Save
    else if Cmd = 'LOAD' then Load
    else if Cmd <> 'QUIT' then Writeln('?? unknown command ', Cmd);
  until Cmd = 'QUIT';
  Dispose(Tasks, Done);
end.
