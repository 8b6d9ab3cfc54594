{ fpc: differs - Free Pascal for Linux has no WinDos unit, and its file names take the DOS path separator '\' as a character }
{ WHEREIS - finds files by a wildcard mask in a whole directory tree, written with WinDos:
  the search path is a PChar buffer extended and cut back as the walk goes down and up
  (StrECopy returns the end to cut at), each level has its own TSearchRec, FileSplit checks
  that the mask has wildcards. Matches are kept on the heap (StrNew) and printed sorted with
  their sizes; the sample tree is made first with CreateDir. }
program WhereIs;

uses WinDos, Strings;

const
  MaxFound = 50;

var
  Found: array[1..MaxFound] of PChar;
  Sizes: array[1..MaxFound] of Longint;
  FoundCount, DirCount: Integer;
  Path: array[0..fsPathName] of Char;
  Mask: array[0..12] of Char;

procedure MakeFile(Name: PChar; Size: Word);
var
  F: file;
  B: Byte;
begin
  Assign(F, Name);
  Rewrite(F, 1);
  B := 0;
  while Size > 0 do
  begin
    BlockWrite(F, B, 1);
    Dec(Size);
  end;
  Close(F);
end;

procedure Walk(Tail: PChar);
var
  SR: TSearchRec;
  NameEnd: PChar;
begin
  Inc(DirCount);
  { the files of this directory that match }
  StrCopy(Tail, Mask);
  FindFirst(Path, faArchive + faReadOnly, SR);
  while DosError = 0 do
  begin
    if FoundCount < MaxFound then
    begin
      StrCopy(Tail, SR.Name);
      Inc(FoundCount);
      Found[FoundCount] := StrNew(Path);
      Sizes[FoundCount] := SR.Size;
    end;
    FindNext(SR);
  end;
  { then every sub-directory }
  StrCopy(Tail, '*.*');
  FindFirst(Path, faDirectory, SR);
  while DosError = 0 do
  begin
    if (SR.Attr and faDirectory <> 0) and (SR.Name[0] <> '.') then
    begin
      NameEnd := StrECopy(Tail, SR.Name);
      StrCopy(NameEnd, '\');
      Walk(NameEnd + 1);
    end;
    FindNext(SR);
  end;
  Tail^ := #0;
end;

procedure Sort;
var
  I, J: Integer;
  P: PChar;
  S: Longint;
begin
  for I := 1 to FoundCount - 1 do
    for J := I + 1 to FoundCount do
      if StrComp(Found[I], Found[J]) > 0 then
      begin
        P := Found[I]; Found[I] := Found[J]; Found[J] := P;
        S := Sizes[I]; Sizes[I] := Sizes[J]; Sizes[J] := S;
      end;
end;

procedure Search(Start, What: PChar);
var
  I: Integer;
  Flags: Word;
  Total: Longint;
begin
  Flags := FileSplit(What, nil, nil, nil);
  Write('searching ', Start, ' for ', What);
  if Flags and fcWildcards = 0 then
    Write(' (one name)');
  Writeln(':');
  StrCopy(Mask, What);
  FoundCount := 0;
  DirCount := 0;
  Walk(StrECopy(Path, Start));
  Sort;
  Total := 0;
  for I := 1 to FoundCount do
  begin
    Writeln(Sizes[I]: 8, '  ', Found[I]);
    Inc(Total, Sizes[I]);
    StrDispose(Found[I]);
  end;
  Writeln(FoundCount, ' file(s), ', Total, ' bytes, in ', DirCount, ' directories');
end;

begin
  CreateDir('TREE');
  CreateDir('TREE\SRC');
  CreateDir('TREE\SRC\UNITS');
  CreateDir('TREE\DOC');
  MakeFile('TREE\MAKE.BAT', 12);
  MakeFile('TREE\SRC\MAIN.PAS', 300);
  MakeFile('TREE\SRC\MAIN.EXE', 1024);
  MakeFile('TREE\SRC\UNITS\SCREEN.PAS', 210);
  MakeFile('TREE\SRC\UNITS\KEYS.PAS', 95);
  MakeFile('TREE\DOC\MAIN.TXT', 40);
  Search('TREE\', '*.PAS');
  Search('TREE\', 'MAIN.*');
  Search('TREE\', 'KEYS.PAS');
  Search('TREE\', '*.OBJ');
end.
