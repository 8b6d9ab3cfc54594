{ fpc: differs - drive letters mapped to host folders; FPC on Unix has no drives }
{ Without ROOPL_DRIVE_C, drive C: is the folder the program started in, and that folder is
  its root: the program makes C:\DATA, writes C:\DATA\POINTS.TXT, changes to C:\DATA and reads
  the file by its bare name, as DOS programs kept their data beside them. GetDir and FExpand
  answer in DOS's terms, and each drive keeps its own current directory. }
program DriveDefault;

uses Dos;

var
  F: Text;
  S: string;
  I, N, Sum, X: Integer;

begin
  GetDir(0, S);
  Writeln('started in ', S);
  MkDir('C:\DATA');
  Assign(F, 'C:\DATA\POINTS.TXT');
  Rewrite(F);
  Writeln(F, 4);
  for I := 1 to 4 do
    Writeln(F, I * I);
  Close(F);
  ChDir('C:\DATA');
  GetDir(0, S);
  Writeln('GetDir(0) = ', S);
  GetDir(3, S);
  Writeln('GetDir(3) = ', S);
  GetDir(5, S);
  Writeln('GetDir(5) = ', S, ' (no drive E:)');
  Writeln('FExpand(''points.txt'') = ', FExpand('points.txt'));
  Assign(F, 'points.txt');
  Reset(F);
  Readln(F, N);
  Sum := 0;
  for I := 1 to N do
  begin
    Readln(F, X);
    Inc(Sum, X);
  end;
  Close(F);
  Writeln('sum of the squares 1..', N, ' = ', Sum);
  ChDir('\');
  GetDir(0, S);
  Writeln('after ChDir(''\''): ', S);
  Assign(F, 'DATA\POINTS.TXT');
  Erase(F);
  RmDir('DATA');
  {$I-} ChDir('DATA'); {$I+}
  Writeln('ChDir to the removed folder: IOResult ', IOResult);
end.
