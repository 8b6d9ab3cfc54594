{ fpc: differs - Free Pascal's Objects declares Compare with its 32-bit Sw_Integer result, so TP's Integer override does not compile there }
PROGRAM PhoneBookSorted;
{ A telephone list kept in name order with a TSortedCollection, the way a 1992 Turbo
  Vision book taught it: the collection holds pointers to records, KeyOf gives the name,
  Compare orders names without regard to case. Look-ups use Search. }

{$X+}
USES Objects;

TYPE
  PEntry = ^TEntry;
  TEntry = RECORD
    Name  : String[24];
    Phone : String[14];
    Ext   : Word;
  END;

  PPhoneBook = ^TPhoneBook;
  TPhoneBook = OBJECT(TSortedCollection)
    FUNCTION  KeyOf(Item: Pointer): Pointer; VIRTUAL;
    FUNCTION  Compare(Key1, Key2: Pointer): Integer; VIRTUAL;
    PROCEDURE FreeItem(Item: Pointer); VIRTUAL;
  END;

FUNCTION UpStr(S: String): String;
VAR I: Integer;
BEGIN
  FOR I := 1 TO Length(S) DO S[I] := UpCase(S[I]);
  UpStr := S;
END;

FUNCTION TPhoneBook.KeyOf(Item: Pointer): Pointer;
BEGIN
  KeyOf := @PEntry(Item)^.Name;
END;

FUNCTION TPhoneBook.Compare(Key1, Key2: Pointer): Integer;
VAR A, B: String;
BEGIN
  A := UpStr(PString(Key1)^);
  B := UpStr(PString(Key2)^);
  IF A < B THEN Compare := -1
  ELSE IF A > B THEN Compare := 1
  ELSE Compare := 0;
END;

PROCEDURE TPhoneBook.FreeItem(Item: Pointer);
VAR E: PEntry;
BEGIN
  E := Item;
  Dispose(E);
END;

FUNCTION NewEntry(AName, APhone: String; AExt: Word): PEntry;
VAR E: PEntry;
BEGIN
  New(E);
  E^.Name := AName;
  E^.Phone := APhone;
  E^.Ext := AExt;
  NewEntry := E;
END;

VAR
  Book: PPhoneBook;
  Dup: PEntry;
  N: Integer;

PROCEDURE PrintBook(Title: String);
VAR Line: Integer;

  PROCEDURE PrintEntry(E: PEntry); FAR;
  BEGIN
    Inc(Line);
    Write(Line:3, '. ', E^.Name, '':25 - Length(E^.Name), E^.Phone);
    IF E^.Ext <> 0 THEN Write('  ext. ', E^.Ext);
    Writeln;
  END;

BEGIN
  Writeln(Title);
  Writeln('----------------------------------------------');
  Line := 0;
  Book^.ForEach(@PrintEntry);
  Writeln;
END;

PROCEDURE LookUp(Who: String);
VAR I: Integer;
BEGIN
  Write('Looking up ', Who, ': ');
  IF Book^.Search(@Who, I) THEN
    WITH PEntry(Book^.At(I))^ DO Writeln(Phone, ' (entry ', I + 1, ')')
  ELSE
    Writeln('not listed, would go before entry ', I + 1);
END;

BEGIN
  Book := New(PPhoneBook, Init(10, 5));
  WITH Book^ DO
  BEGIN
    Insert(NewEntry('Morrison, Kate',  '(415) 555-0142', 211));
    Insert(NewEntry('abbott, jim',     '(415) 555-0190', 0));
    Insert(NewEntry('Nguyen, Lan',     '(408) 555-0177', 305));
    Insert(NewEntry('Baxter, Ruth',    '(415) 555-0108', 0));
    Insert(NewEntry('de Groot, Pieter','(510) 555-0133', 17));
    Insert(NewEntry('Zimmer, Hans',    '(415) 555-0111', 0));
    Insert(NewEntry('Ellis, Dana',     '(408) 555-0165', 42));
  END;
  PrintBook('OFFICE TELEPHONE LIST');
  { a second entry under a name already listed is not taken: Duplicates is False }
  Dup := NewEntry('ABBOTT, JIM', '(000) 000-0000', 1);
  N := Book^.Count;
  Book^.Insert(Dup);
  Writeln('Entries after a duplicate: ', Book^.Count);
  IF Book^.Count = N THEN Dispose(Dup);   { not taken: still ours }
  LookUp('Nguyen, Lan');
  LookUp('BAXTER, RUTH');
  LookUp('Chen, Wei');
  Book^.AtFree(0);
  Book^.Insert(NewEntry('Chen, Wei', '(650) 555-0123', 88));
  PrintBook('AFTER THE CHANGES');
  Dispose(Book, Done);
END.
