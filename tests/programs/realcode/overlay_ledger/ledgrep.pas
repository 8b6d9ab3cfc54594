{ LEDGREP - the reports (overlaid). }
{$O+,F+}
unit LedgRep;

interface

uses LedgSet;

procedure MonthReport(var B: TBook);
procedure CategoryReport(var B: TBook);

implementation

function Money(Cents: Longint): string;
var
  S, C: string;
begin
  Str(Abs(Cents) div 100, S);
  Str(Abs(Cents) mod 100: 2, C);
  if C[1] = ' ' then
    C[1] := '0';
  if Cents < 0 then
    S := '-' + S;
  Money := S + ',' + C;
end;

procedure MonthReport(var B: TBook);
var
  I: Integer;
  Balance: Longint;
begin
  Writeln('Account of ', B.Owner, ' in ', B.Currency);
  Balance := 0;
  for I := 1 to B.Count do
    with B.Entries[I] do
    begin
      Inc(Balance, Cents);
      Writeln('  ', What, '': 15 - Length(What), Money(Cents): 12, Money(Balance): 12);
    end;
  Writeln('  balance', Money(Balance): 32);
end;

procedure CategoryReport(var B: TBook);
var
  I: Integer;
  Income, Spent: Longint;
begin
  Income := 0;
  Spent := 0;
  for I := 1 to B.Count do
    if B.Entries[I].Cents > 0 then
      Inc(Income, B.Entries[I].Cents)
    else
      Inc(Spent, -B.Entries[I].Cents);
  Writeln('income ', Money(Income), ', spent ', Money(Spent), ', saved ',
    Income * 100 div (Income + Spent), '% of the turnover');
end;

end.
