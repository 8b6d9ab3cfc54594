unit ClubFormat;
{ page layout of the lists; Printer is used for printed copies (not by
  this program), Dos for the date stamp it leaves out of test runs }

interface

procedure Heading(const Title: string);
procedure Line(N: integer);
procedure Footer(Paid: integer);

implementation

uses Dos, Printer, ClubMembers;

procedure Rule;
var K: integer;
begin
  for K := 1 to 44 do Write('=');
  Writeln;
end;

procedure Heading(const Title: string);
begin
  Rule;
  Writeln(Title);
  Rule;
end;

procedure Line(N: integer);
begin
  with Members[N] do
  begin
    Write(N: 2, '. ', Surname, ', ', Forename, '': 28 - Length(Surname) - Length(Forename));
    Write(Joined: 6);
    if Paid then Writeln('  paid') else Writeln('  due');
  end;
end;

procedure Footer(Paid: integer);
begin
  Rule;
  Writeln(Count, ' members, ', Paid, ' paid, ', Count - Paid, ' due');
end;

end.
