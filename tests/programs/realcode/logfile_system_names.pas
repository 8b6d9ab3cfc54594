{ fpc: same }
{ LOGFILE.PAS - a log object whose methods are named like the standard
  routines they wrap (Assign, Write, Close, Delete): inside the methods the
  standard ones are reached as System.Assign, System.Writeln, System.Close,
  the way TP 6/7 code did it, since the bare name means the method. }
program LogFile;

type
  Log = object
    F: Text;
    Lines: System.Integer;
    Name: string[12];
    procedure Assign(const AName: string);
    procedure Write(const S: string);
    procedure Close;
    procedure Delete;
  end;

procedure Log.Assign(const AName: string);
begin
  Name := AName;
  System.Assign(F, Name);
  System.Rewrite(F);
  Lines := 0;
end;

procedure Log.Write(const S: string);
begin
  Inc(Lines);
  System.Writeln(F, Lines: 3, ': ', S);
end;

procedure Log.Close;
begin
  System.Close(F);
end;

procedure Log.Delete;
begin
  System.Erase(F);
end;

var
  L: Log;
  Line, Word1: string;
  P: integer;

begin
  L.Assign('RUN.LOG');
  L.Write('started');
  Line := 'move to pallet position 3';
  { System.Delete and System.Pos, as the object has a Delete of its own }
  while Line <> '' do
  begin
    P := System.Pos(' ', Line);
    if P = 0 then P := Length(Line) + 1;
    Word1 := System.Copy(Line, 1, P - 1);
    System.Delete(Line, 1, P);
    L.Write('word ' + Word1);
  end;
  L.Write('finished');
  L.Close;
  System.Assign(L.F, 'RUN.LOG');
  System.Reset(L.F);
  while not System.Eof(L.F) do
  begin
    System.Readln(L.F, Line);
    System.Writeln(Line);
  end;
  System.Close(L.F);
  L.Delete;
  System.Writeln(L.Lines, ' lines logged, pi = ', System.Pi: 6: 4);
end.
