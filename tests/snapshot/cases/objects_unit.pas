program ObjectsUnit;
{ The Objects unit's idioms as roopc translates them (docs/codegen.md, "The Objects unit"):
  a far local procedure given to ForEach and a local function to FirstThat, a stream
  registration record (VmtLink: Ofs(TypeOf(T)^), Load: @T.Load, Store: @T.Store), and a
  TObject descendant whose fields TObject.Init zero-fills. }
uses Objects;

type
  PTask = ^TTask;
  TTask = object(TObject)
    Title: PString;
    Hours: Integer;
    constructor Init(ATitle: String; AHours: Integer);
    constructor Load(var S: TStream);
    procedure Store(var S: TStream);
    destructor Done; virtual;
  end;

const
  RTask: TStreamRec = (
    ObjType: 1200;
    VmtLink: Ofs(TypeOf(TTask)^);
    Load: @TTask.Load;
    Store: @TTask.Store);

constructor TTask.Init(ATitle: String; AHours: Integer);
begin
  inherited Init;
  Title := NewStr(ATitle);
  Hours := AHours;
end;

constructor TTask.Load(var S: TStream);
begin
  Title := S.ReadStr;
  S.Read(Hours, SizeOf(Hours));
end;

procedure TTask.Store(var S: TStream);
begin
  S.WriteStr(Title);
  S.Write(Hours, SizeOf(Hours));
end;

destructor TTask.Done;
begin
  DisposeStr(Title);
  inherited Done;
end;

procedure Report(Tasks: PCollection; Limit: Integer);
var
  Total: Integer;
  Big: PTask;

  procedure AddUp(T: PTask); far;
  begin
    Inc(Total, T^.Hours);
  end;

  function TooBig(T: PTask): Boolean; far;
  begin
    TooBig := T^.Hours > Limit;
  end;

begin
  Total := 0;
  Tasks^.ForEach(@AddUp);
  Big := Tasks^.FirstThat(@TooBig);
  Writeln(Total, ' hours');
  if Big <> nil then
    Writeln('too big: ', Big^.Title^);
end;

var
  Tasks: PCollection;

begin
  RegisterType(RTask);
  Tasks := New(PCollection, Init(4, 4));
  Tasks^.Insert(New(PTask, Init('design', 6)));
  Tasks^.Insert(New(PTask, Init('code', 20)));
  Report(Tasks, 10);
  Dispose(Tasks, Done);
end.
