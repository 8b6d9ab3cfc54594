unit ClubMembers;
{ the member table; the unit's name is longer than its DOS file name }

interface

type
  Member = record
    Surname: string[16];
    Forename: string[12];
    Joined: integer;
    Paid: boolean;
  end;

var
  Members: array[1..20] of Member;
  Count: integer;

procedure AddMember(const S, F: string; Year: integer; HasPaid: boolean);

implementation

procedure AddMember(const S, F: string; Year: integer; HasPaid: boolean);
begin
  Inc(Count);
  with Members[Count] do
  begin
    Surname := S; Forename := F; Joined := Year; Paid := HasPaid;
  end;
end;

begin
  Count := 0;
end.
