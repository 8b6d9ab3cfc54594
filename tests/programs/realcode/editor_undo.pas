{ fpc: same }
program EditorUndo;
{ The undo buffer of a small line editor: before each change the whole text is written to
  a TMemoryStream with WriteStr (a length byte and the characters, nil for an empty line),
  one stream per step, kept in a TCollection; Undo reads the newest back with ReadStr. }

uses Objects;

const
  MaxLines = 20;

type
  TText = record
    Count: Integer;
    Lines: array[1..MaxLines] of String[60];
  end;

  PSnapshot = ^TSnapshot;
  TSnapshot = object(TMemoryStream)
    Action: String[20];
    constructor Take(var T: TText; What: String);
    procedure Restore(var T: TText);
  end;

  PUndoList = ^TUndoList;
  TUndoList = object(TCollection)
    procedure Push(P: PSnapshot);
    function Pop: PSnapshot;
  end;

constructor TSnapshot.Take(var T: TText; What: String);
var
  I: Integer;
  P: PString;
begin
  inherited Init(256, 128);
  Action := What;
  Write(T.Count, SizeOf(T.Count));
  for I := 1 to T.Count do
  begin
    P := NewStr(T.Lines[I]);
    WriteStr(P);
    DisposeStr(P);
  end;
end;

procedure TSnapshot.Restore(var T: TText);
var
  I: Integer;
  P: PString;
begin
  Seek(0);
  Read(T.Count, SizeOf(T.Count));
  for I := 1 to T.Count do
  begin
    P := ReadStr;
    if P = nil then
      T.Lines[I] := ''
    else
    begin
      T.Lines[I] := P^;
      DisposeStr(P);
    end;
  end;
end;

procedure TUndoList.Push(P: PSnapshot);
begin
  Insert(P);
end;

function TUndoList.Pop: PSnapshot;
begin
  if Count = 0 then
    Pop := nil
  else
  begin
    Pop := At(Count - 1);
    AtDelete(Count - 1);
  end;
end;

var
  Text: TText;
  Undo: TUndoList;

procedure Show(const Title: String);
var
  I: Integer;
begin
  Writeln('--- ', Title, ' (', Text.Count, ' lines, ', Undo.Count, ' undo steps)');
  for I := 1 to Text.Count do
    Writeln(I:2, ': ', Text.Lines[I]);
end;

procedure InsertLine(At: Integer; const S: String);
var
  I: Integer;
begin
  Undo.Push(New(PSnapshot, Take(Text, 'insert')));
  for I := Text.Count downto At do
    Text.Lines[I + 1] := Text.Lines[I];
  Text.Lines[At] := S;
  Inc(Text.Count);
end;

procedure DeleteLine(At: Integer);
var
  I: Integer;
begin
  Undo.Push(New(PSnapshot, Take(Text, 'delete')));
  for I := At to Text.Count - 1 do
    Text.Lines[I] := Text.Lines[I + 1];
  Dec(Text.Count);
end;

procedure ReplaceWord(const Old, New_: String);
var
  I, P: Integer;
begin
  Undo.Push(New(PSnapshot, Take(Text, 'replace')));
  for I := 1 to Text.Count do
  begin
    P := Pos(Old, Text.Lines[I]);
    while P > 0 do
    begin
      Delete(Text.Lines[I], P, Length(Old));
      System.Insert(New_, Text.Lines[I], P);
      P := Pos(Old, Text.Lines[I]);
    end;
  end;
end;

procedure UndoLast;
var
  S: PSnapshot;
begin
  S := Undo.Pop;
  if S = nil then
    Writeln('(nothing to undo)')
  else
  begin
    Writeln('undo ', S^.Action, ' (', S^.GetSize, ' bytes kept)');
    S^.Restore(Text);
    Dispose(S, Done);
  end;
end;

begin
  Undo.Init(8, 8);
  Text.Count := 0;
  InsertLine(1, 'program Hello;');
  InsertLine(2, 'begin');
  InsertLine(3, '  writeln(''Hello, world'');');
  InsertLine(4, 'end.');
  InsertLine(2, '');
  Show('typed in');
  ReplaceWord('writeln', 'WriteLn');
  DeleteLine(2);
  Show('edited');
  UndoLast;
  Show('one undo');
  UndoLast;
  UndoLast;
  Show('three undos');
  while Undo.Count > 0 do
    UndoLast;
  UndoLast;
  Show('all undone');
  Undo.Done;
end.
