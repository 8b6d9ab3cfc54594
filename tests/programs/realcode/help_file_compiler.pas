{ fpc: differs - TP's TStreamRec holds VmtLink as a word (Ofs(TypeOf(T)^)); Free Pascal's holds a pointer, so the registration record does not compile there }
program HelpFileCompiler;
{ A tiny help system in two halves, as shareware of 1993 did it: the compiler reads topic
  text (lines starting with '.topic NAME' open a topic) from standard input and stores each
  topic as a TLines (a TStringCollection keeping its lines in order, registered with the
  Load and Store it inherits) in a TResourceFile (HELP.RES), keyed by the
  topic's name; the viewer opens the file again, lists the index in key order and shows
  topics by name, following 'see:' cross references. }

uses Objects;

type
  { the lines of a topic, in the order written: never sorted }
  PLines = ^TLines;
  TLines = object(TStringCollection)
    procedure Insert(Item: Pointer); virtual;
  end;

procedure TLines.Insert(Item: Pointer);
begin
  AtInsert(Count, Item);
end;

const
  { TLines streams as its ancestors do: their Load and Store, under a number of its own }
  RLines: TStreamRec = (
    ObjType: 1000;
    VmtLink: Ofs(TypeOf(TLines)^);
    Load: @TLines.Load;
    Store: @TLines.Store);

procedure Compile;
var
  Res: TResourceFile;
  Topic: PLines;
  Name, Line: String;
  Topics: Integer;

  procedure Flush;
  begin
    if Topic <> nil then
    begin
      Res.Put(Topic, Name);
      Dispose(Topic, Done);
      Topic := nil;
      Inc(Topics);
    end;
  end;

begin
  Res.Init(New(PBufStream, Init('HELP.RES', stCreate, 1024)));
  Topic := nil;
  Topics := 0;
  while not Eof do
  begin
    Readln(Line);
    if Copy(Line, 1, 7) = '.topic ' then
    begin
      Flush;
      Name := Copy(Line, 8, 255);
      Topic := New(PLines, Init(8, 8));
    end
    else if Topic <> nil then
      Topic^.Insert(NewStr(Line));
  end;
  Flush;
  Writeln('compiled ', Topics, ' topics into HELP.RES');
  Res.Done;
end;

var
  Help: TResourceFile;

procedure ShowTopic(const Name: String; Depth: Integer);
var
  Lines: PStringCollection;
  SeeAlso: String;

  procedure Print(P: PString); far;
  begin
    if P = nil then
      Writeln
    else if Copy(P^, 1, 5) = 'see: ' then
      SeeAlso := Copy(P^, 6, 255)
    else
      Writeln('': Depth * 4, P^);
  end;

begin
  Lines := PStringCollection(Help.Get(Name));
  if Lines = nil then
  begin
    Writeln('': Depth * 4, '(no help on "', Name, '")');
    Exit;
  end;
  Writeln('': Depth * 4, '== ', Name, ' ==');
  SeeAlso := '';
  Lines^.ForEach(@Print);
  Dispose(Lines, Done);
  if (SeeAlso <> '') and (Depth < 2) then
    ShowTopic(SeeAlso, Depth + 1);
end;

procedure View;
var
  I: Integer;
begin
  Help.Init(New(PBufStream, Init('HELP.RES', stOpenRead, 1024)));
  Write('index:');
  for I := 0 to Help.Count - 1 do
    Write(' [', Help.KeyAt(I), ']');
  Writeln;
  ShowTopic('Saving', 0);
  ShowTopic('Printing', 0);
  ShowTopic('Macros', 0);
  Help.Done;
end;

begin
  RegisterObjects;
  RegisterType(RLines);
  Compile;
  View;
end.
