{ LEDGSET - the ledger's data and its setup (overlaid). }
{$O+,F+}
unit LedgSet;

interface

const
  MaxEntries = 20;

type
  TEntry = record
    What: string[15];
    Cents: Longint;
  end;
  TBook = record
    Owner: string[20];
    Currency: string[3];
    Count: Integer;
    Entries: array[1..MaxEntries] of TEntry;
  end;

procedure DefaultSetup(var B: TBook);
procedure AddEntry(var B: TBook; const What: string; Cents: Longint);

implementation

procedure DefaultSetup(var B: TBook);
begin
  B.Owner := 'The Millers';
  B.Currency := 'DM';
  B.Count := 0;
end;

procedure AddEntry(var B: TBook; const What: string; Cents: Longint);
begin
  if B.Count < MaxEntries then
  begin
    Inc(B.Count);
    B.Entries[B.Count].What := What;
    B.Entries[B.Count].Cents := Cents;
  end;
end;

end.
