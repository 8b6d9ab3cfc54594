{ fpc: same }
program objunit_tobject_zero;
{ TObject.Init zero-fills every field of the object after its VMT link, whatever the
  descendant: a field set before `inherited Init` is cleared again, and an object used
  before starts from zeros when its constructor runs again. Free disposes of the object. }
uses Objects;

type
  PCounter = ^TCounter;
  TCounter = object(TObject)
    Name: string[20];
    Hits: Integer;
    Total: Longint;
    Ratio: Real;
    Next: PCounter;
    Flags: set of 0..15;
    constructor Init(AName: String);
    constructor InitLate(AName: String);
    procedure Hit(N: Integer);
    procedure Show;
  end;

  PBigCounter = ^TBigCounter;
  TBigCounter = object(TCounter)
    Peak: Integer;
    Log: array[1..3] of Integer;
    constructor Init(AName: String);
    destructor Done; virtual;
  end;

var
  Freed: Integer;

constructor TCounter.Init(AName: String);
begin
  inherited Init;
  Name := AName;
end;

{ the fields set before inherited Init do not survive it }
constructor TCounter.InitLate(AName: String);
begin
  Hits := 99;
  Total := 123456;
  Name := AName;
  inherited Init;
end;

procedure TCounter.Hit(N: Integer);
begin
  Inc(Hits);
  Inc(Total, N);
  Ratio := Total / Hits;
  Include(Flags, Hits mod 16);
end;

procedure TCounter.Show;
var
  I, InSet: Integer;
begin
  InSet := 0;
  for I := 0 to 15 do
    if I in Flags then
      Inc(InSet);
  Writeln('[', Name, '] hits=', Hits, ' total=', Total, ' ratio=', Ratio:0:2,
    ' next=', Next = nil, ' flags=', InSet);
end;

constructor TBigCounter.Init(AName: String);
begin
  Peak := 7;         { cleared by TObject.Init below }
  Log[2] := 5;
  TCounter.Init(AName);
end;

destructor TBigCounter.Done;
begin
  Inc(Freed);
  inherited Done;
end;

var
  C: TCounter;
  B: PBigCounter;
  I: Integer;

begin
  C.Init('first');
  C.Hit(10);
  C.Hit(25);
  C.Next := @C;
  C.Show;
  { the same variable again: Init starts it from zeros }
  C.Init('second');
  C.Show;
  C.Hit(4);
  C.InitLate('late');
  C.Show;

  New(B, Init('big'));
  Write('peak=', B^.Peak, ' log=');
  for I := 1 to 3 do
    Write(B^.Log[I], ' ');
  Writeln;
  B^.Hit(3);
  B^.Peak := 3;
  B^.Log[1] := 1;
  B^.Init('again');
  B^.Show;
  Writeln('peak=', B^.Peak, ' log1=', B^.Log[1]);
  B^.Free;
  Writeln('freed ', Freed);
end.
