{ fpc: same }
{ LEDGER - a small cash book.  The unit LEDGIO holds the entries and the
  line counter Row, which the program's procedures use as their FOR
  counter; the program body is in REPORT.INC, whose final END. ends the
  source: the lines after the $I below are the old body, never read. }
program Ledger;

uses LedgIO;

var
  Balance: longint;

procedure Book(const What: string; Pence: longint);
begin
  if NEntries < MaxEntries then
  begin
    Inc(NEntries);
    Entries[NEntries].Text := What;
    Entries[NEntries].Amount := Pence;
  end;
end;

procedure PrintAll;
begin
  for Row := 1 to NEntries do
  begin
    Balance := Balance + Entries[Row].Amount;
    Writeln(Row: 3, '  ', Entries[Row].Text, '': 18 - Length(Entries[Row].Text),
            Pounds(Entries[Row].Amount): 10, Pounds(Balance): 10);
  end;
end;

{$I report.inc}
begin  { the body before REPORT.INC: kept for reference, Turbo Pascal never sees it
  Writeln('old report');
end.
