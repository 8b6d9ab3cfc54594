{ fpc: same }
{ CLUBLIST - prints the membership list.  Its units have long names but
  live in DOS files of eight letters, as Turbo Pascal found them: unit
  ClubMembers in CLUBMEMB.PAS, unit ClubFormat in CLUBFORM.PAS (which uses
  Printer, for the day the list goes to paper, and Dos). }
program ClubList;

uses ClubMembers, ClubFormat;

var
  I: integer;
  Paid: integer;

begin
  AddMember('Harris', 'Joan', 1978, True);
  AddMember('Okafor', 'Chidi', 1985, True);
  AddMember('Lindqvist', 'Per', 1990, False);
  AddMember('Moreau', 'Claire', 1982, True);
  Heading('Members of the Radio Club');
  Paid := 0;
  for I := 1 to Count do
  begin
    Line(I);
    if Members[I].Paid then Inc(Paid);
  end;
  Footer(Paid);
end.
