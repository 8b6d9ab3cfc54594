{ fpc: differs - TP's TStreamRec holds VmtLink as a word (Ofs(TypeOf(T)^)); Free Pascal's holds a pointer, so the registration records do not compile there }
program AddressBook;
{ An address book saved to disk with Turbo Vision streams: the contacts are objects of a
  registered type with Load and Store, the book a TStringCollection-like sorted collection
  registered too; Put writes the whole book to ADDRESS.DAT through a TBufStream, Get reads
  it back in the next session, which adds a contact and saves again. }

uses Objects;

type
  PContact = ^TContact;
  TContact = object(TObject)
    Name, Street, City: PString;
    Phone: String[15];
    Birthday: record
      Day, Month: Byte;
    end;
    constructor Init(AName, AStreet, ACity, APhone: String; ADay, AMonth: Byte);
    constructor Load(var S: TStream);
    procedure Store(var S: TStream);
    destructor Done; virtual;
    procedure Print;
  end;

  PBook = ^TBook;
  TBook = object(TSortedCollection)
    function KeyOf(Item: Pointer): Pointer; virtual;
    function Compare(Key1, Key2: Pointer): Integer; virtual;
  end;

const
  RContact: TStreamRec = (
    ObjType: 1500;
    VmtLink: Ofs(TypeOf(TContact)^);
    Load: @TContact.Load;
    Store: @TContact.Store);
  RBook: TStreamRec = (
    ObjType: 1501;
    VmtLink: Ofs(TypeOf(TBook)^);
    Load: @TBook.Load;
    Store: @TBook.Store);

  FileName = 'ADDRESS.DAT';

constructor TContact.Init(AName, AStreet, ACity, APhone: String; ADay, AMonth: Byte);
begin
  inherited Init;
  Name := NewStr(AName);
  Street := NewStr(AStreet);
  City := NewStr(ACity);
  Phone := APhone;
  Birthday.Day := ADay;
  Birthday.Month := AMonth;
end;

constructor TContact.Load(var S: TStream);
begin
  Name := S.ReadStr;
  Street := S.ReadStr;
  City := S.ReadStr;
  S.Read(Phone, SizeOf(Phone));
  S.Read(Birthday, SizeOf(Birthday));
end;

procedure TContact.Store(var S: TStream);
begin
  S.WriteStr(Name);
  S.WriteStr(Street);
  S.WriteStr(City);
  S.Write(Phone, SizeOf(Phone));
  S.Write(Birthday, SizeOf(Birthday));
end;

destructor TContact.Done;
begin
  DisposeStr(Name);
  DisposeStr(Street);
  DisposeStr(City);
  inherited Done;
end;

function Txt(P: PString): String;
begin
  if P = nil then Txt := '' else Txt := P^;
end;

procedure TContact.Print;
begin
  Writeln(Txt(Name));
  if Street <> nil then Writeln('  ', Street^);
  Writeln('  ', Txt(City), '   Tel. ', Phone, '   born ', Birthday.Day, '/', Birthday.Month);
end;

function TBook.KeyOf(Item: Pointer): Pointer;
begin
  KeyOf := PContact(Item)^.Name;
end;

function TBook.Compare(Key1, Key2: Pointer): Integer;
begin
  if PString(Key1)^ < PString(Key2)^ then Compare := -1
  else if PString(Key1)^ > PString(Key2)^ then Compare := 1
  else Compare := 0;
end;

procedure Save(Book: PBook);
var
  F: TBufStream;
begin
  F.Init(FileName, stCreate, 1024);
  F.Put(Book);
  if F.Status <> stOk then
    Writeln('Error ', F.Status, ' saving ', FileName);
  Writeln('Saved ', Book^.Count, ' contacts, ', F.GetSize, ' bytes');
  F.Done;
end;

function Load: PBook;
var
  F: TBufStream;
begin
  F.Init(FileName, stOpenRead, 1024);
  if F.Status <> stOk then
  begin
    Writeln('Cannot open ', FileName, ' (DOS error ', F.ErrorInfo, ')');
    Load := nil;
  end
  else
    Load := PBook(F.Get);
  F.Done;
end;

procedure PrintBook(Book: PBook);

  procedure PrintOne(C: PContact); far;
  begin
    C^.Print;
  end;

begin
  Writeln('=== ', Book^.Count, ' contacts ===');
  Book^.ForEach(@PrintOne);
end;

procedure BirthdaysIn(Book: PBook; Month: Byte);
var
  Found: Integer;

  procedure Check(C: PContact); far;
  begin
    if C^.Birthday.Month = Month then
    begin
      Writeln('  ', C^.Name^, ' on the ', C^.Birthday.Day);
      Inc(Found);
    end;
  end;

begin
  Found := 0;
  Writeln('Birthdays in month ', Month, ':');
  Book^.ForEach(@Check);
  if Found = 0 then Writeln('  none');
end;

var
  Book: PBook;

begin
  RegisterType(RContact);
  RegisterType(RBook);
  Book := Load;
  if Book = nil then
  begin
    Book := New(PBook, Init(10, 10));
    Book^.Insert(New(PContact, Init('Schmidt, Erika', 'Hauptstr. 12', 'Bonn',
      '0228-471122', 3, 9)));
    Book^.Insert(New(PContact, Init('Brown, Tom', '', 'Leeds', '0113-496000', 21, 4)));
    Book^.Insert(New(PContact, Init('Rossi, Marco', 'Via Roma 5', 'Torino',
      '011-5550123', 9, 9)));
  end;
  PrintBook(Book);
  Save(Book);
  Dispose(Book, Done);

  Writeln;
  Writeln('--- next session ---');
  Book := Load;
  Book^.Insert(New(PContact, Init('Aalto, Liisa', 'Mannerheimintie 3', 'Helsinki',
    '09-1234567', 30, 9)));
  PrintBook(Book);
  BirthdaysIn(Book, 9);
  BirthdaysIn(Book, 12);
  Save(Book);
  Dispose(Book, Done);
end.
