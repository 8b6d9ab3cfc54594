{ fpc: differs - Free Pascal's SearchRec on Linux has other fields and another size }
program DosRecordsFields;
{ The Dos unit's records as programs of the time used them: fields handed to
  their own parsing routines as var parameters, and records written to a log
  file with SizeOf, which is TP's (DateTime 12 bytes, SearchRec 43) }
uses Dos;
var
  Stamp: DateTime;
  Entry: SearchRec;
  Log: file;
  Packed4: Longint;
  Back: DateTime;

procedure ParseTime(const S: string; var H, M: Word);
var
  Code: Integer;
begin
  Val(Copy(S, 1, 2), H, Code);
  Val(Copy(S, 4, 2), M, Code);
end;

procedure Bump(var L: Longint);
begin
  Inc(L, 1000);
end;

begin
  FillChar(Stamp, SizeOf(Stamp), 0);
  Stamp.Year := 1993; Stamp.Month := 4; Stamp.Day := 12;
  ParseTime('14:35', Stamp.Hour, Stamp.Min);
  Writeln(Stamp.Hour, ':', Stamp.Min, ' on ', Stamp.Day, '.', Stamp.Month, '.', Stamp.Year);
  PackTime(Stamp, Packed4);
  UnpackTime(Packed4, Back);
  Writeln('packed and back: ', Back.Hour, ':', Back.Min);
  FillChar(Entry, SizeOf(Entry), 0);
  Entry.Name := 'REPORT.TXT';
  Entry.Size := 2000;
  Bump(Entry.Size);
  Entry.Time := Packed4;
  Writeln(Entry.Name, ' ', Entry.Size, ' bytes');
  Writeln('SizeOf: ', SizeOf(DateTime), ' ', SizeOf(SearchRec));
  Assign(Log, 'DIRLOG.DAT');
  Rewrite(Log, 1);
  BlockWrite(Log, Entry, SizeOf(Entry));
  BlockWrite(Log, Stamp, SizeOf(Stamp));
  Writeln('log: ', FileSize(Log), ' bytes');
  Close(Log);
  Reset(Log, 1);
  FillChar(Entry, SizeOf(Entry), 0);
  BlockRead(Log, Entry, SizeOf(Entry));
  Close(Log);
  Erase(Log);
  Writeln('read back: ', Entry.Name, ' ', Entry.Size, ' ', Entry.Time = Packed4);
end.
