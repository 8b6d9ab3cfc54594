{ fpc: differs - Free Pascal 3.2.2's TStringList.Get never returns for a number the list does not hold (TP gives '') }
program objunit_stringlist;
{ TStrListMaker collects numbered strings (runs of consecutive numbers share an index entry)
  and stores them; TStringList loads them and gives a string by its number, '' for a number
  it does not hold. RStrListMaker and RStringList share ObjType 52: a program registers the
  one it uses, so here the two meet through Store and Load directly. }
uses Objects;

var
  Maker: TStrListMaker;
  List: TStringList;
  S: TDosStream;
  I: Integer;
  Count: Integer;

begin
  Maker.Init(2048, 32);
  Maker.Put(1, 'File not found');
  Maker.Put(2, 'Path not found');
  Maker.Put(3, 'Too many open files');
  Maker.Put(5, 'Access denied');
  for I := 100 to 119 do
    Maker.Put(I, 'Message ' + Chr(Ord('A') + I - 100));
  S.Init('messages.stl', stCreate);
  Maker.Store(S);
  Writeln('stored, status ', S.Status);
  S.Done;
  Maker.Done;

  S.Init('messages.stl', stOpenRead);
  List.Load(S);
  Writeln('1: ', List.Get(1));
  Writeln('3: ', List.Get(3));
  Writeln('4: "', List.Get(4), '"');
  Writeln('5: ', List.Get(5));
  Count := 0;
  for I := 90 to 130 do
    if List.Get(I) <> '' then
      Inc(Count);
  Writeln('messages 90..130: ', Count, ', 115: ', List.Get(115), ', 119: ', List.Get(119));
  List.Done;
  S.Done;
end.
