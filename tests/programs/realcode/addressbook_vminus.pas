{ fpc: same }
{$V-}
{ ADDRBOOK.PAS - a club address list.  The editing routines take
  "var S: string" and are called with the record's string[20] and
  string[30] fields: the V- switch relaxes Turbo Pascal's check that a string
  variable passed by reference has exactly the parameter's type.  The
  routines never make a string longer than the field it came from. }
program AddrBook;

type
  Member = record
    Name: string[20];
    Street: string[30];
    Town: string[16];
    Phone: string[12];
  end;

const
  NMembers = 4;

var
  Book: array[1..NMembers] of Member;
  I: integer;
  Key: string[20];

procedure Squeeze(var S: string);        { runs of blanks become one }
var I: integer;
begin
  I := 1;
  while I < Length(S) do
    if (S[I] = ' ') and (S[I + 1] = ' ') then Delete(S, I, 1)
    else Inc(I);
  while (Length(S) > 0) and (S[1] = ' ') do Delete(S, 1, 1);
  while (Length(S) > 0) and (S[Length(S)] = ' ') do Delete(S, Length(S), 1);
end;

procedure Capitalise(var S: string);      { first letter of each word }
var I: integer; Start: boolean;
begin
  Start := True;
  for I := 1 to Length(S) do
  begin
    if Start and (S[I] in ['a'..'z']) then S[I] := Chr(Ord(S[I]) - 32)
    else if not Start and (S[I] in ['A'..'Z']) then S[I] := Chr(Ord(S[I]) + 32);
    Start := S[I] in [' ', '-', ''''];
  end;
end;

procedure Digits(var S: string);          { keep the digits of a phone number }
var I: integer;
begin
  for I := Length(S) downto 1 do
    if not (S[I] in ['0'..'9']) then Delete(S, I, 1);
end;

procedure Tidy(var M: Member);
begin
  Squeeze(M.Name); Capitalise(M.Name);
  Squeeze(M.Street); Capitalise(M.Street);
  Squeeze(M.Town); Capitalise(M.Town);
  Digits(M.Phone);
end;

procedure Enter(N: integer; const AName, AStreet, ATown, APhone: string);
begin
  with Book[N] do
  begin
    Name := AName; Street := AStreet; Town := ATown; Phone := APhone;
  end;
end;

begin
  Enter(1, '  o''BRIEN,   mary ', '12  high street', 'LEEDS', '(0532) 44-1234');
  Enter(2, 'SMITH-JONES, PETER', ' 3 the   green', '  york ', '0904 61 23 09');
  Enter(3, 'van der berg, ANNA', 'flat 2,  14 mill lane', 'hull', '0482-11 22 33');
  Enter(4, 'lee, kim', '7 station road', 'BRADFORD', '0274/555 0101');
  for I := 1 to NMembers do Tidy(Book[I]);
  for I := 1 to NMembers do
    with Book[I] do
      Writeln(Name: 20, ' | ', Street: 22, ' | ', Town: 8, ' | ', Phone);
  { a search key of another string type goes to the same routines }
  Key := 'smith-jones,  peter';
  Squeeze(Key); Capitalise(Key);
  for I := 1 to NMembers do
    if Book[I].Name = Key then Writeln('found ', Key, ' at ', I);
end.
