{ fpc: differs - Free Pascal's Dos unit for Linux reports a missing file as DosError 3 (path not found) and sets no Archive attribute; DOS gives 2 and marks new files Archive }
{ The Dos unit's GetFAttr, SetFAttr, GetFTime and SetFTime on assigned file variables, and
  the DOS error codes DosError reports: 2 file not found, 3 path not found, 18 no more files. }
program DosFileAttr;

uses Dos;

var
  F: Text;
  Attr: Word;
  Time: Longint;
  DT: DateTime;
  SR: SearchRec;

procedure ShowAttr(const Name: string);
begin
  Assign(F, Name);
  GetFAttr(F, Attr);
  Write(Name, ': DosError ', DosError);
  if DosError = 0 then
  begin
    if Attr and Directory <> 0 then Write(' directory');
    if Attr and ReadOnly <> 0 then Write(' read-only');
    if Attr and Archive <> 0 then Write(' archive');
  end;
  Writeln;
end;

begin
  Assign(F, 'ATTR.TXT');
  Rewrite(F);
  Writeln(F, 'a file with a date');
  Close(F);
  Reset(F); { DOS sets the time of an open file; written data would change it again }
  DT.Year := 1993; DT.Month := 11; DT.Day := 23;
  DT.Hour := 14; DT.Min := 5; DT.Sec := 40;
  PackTime(DT, Time);
  SetFTime(F, Time);
  Writeln('SetFTime: DosError ', DosError);
  Close(F);
  Reset(F);
  GetFTime(F, Time);
  Close(F);
  UnpackTime(Time, DT);
  Writeln('GetFTime: ', DT.Year, '-', DT.Month, '-', DT.Day, ' ', DT.Hour, ':', DT.Min, ':', DT.Sec);

  ShowAttr('ATTR.TXT');
  ShowAttr('NOSUCH.TXT');
  ShowAttr('NODIR\NOSUCH.TXT');
  ShowAttr('.');

  FindFirst('*.XYZ', AnyFile, SR);
  Writeln('FindFirst *.XYZ: DosError ', DosError);
  FindFirst('ATTR.*', AnyFile, SR);
  Writeln('FindFirst ATTR.*: ', SR.Name, ', DosError ', DosError);
  FindNext(SR);
  Writeln('FindNext: DosError ', DosError);

  Assign(F, 'ATTR.TXT');
  Erase(F);
  ShowAttr('ATTR.TXT');
end.
