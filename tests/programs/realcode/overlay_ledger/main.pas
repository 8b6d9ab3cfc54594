{ fpc: same }
{ LEDGER - a household ledger laid out for TP 7's overlay manager, as programs that had to
  fit in 640 KB were: the rarely used parts (setup, reports) live in units compiled with
  $O+ and named by $O in the program, LedgOvr initialises the overlay manager before any
  overlaid code runs (it comes first in the uses clause, after Overlay). In a native
  executable nothing is overlaid and the program runs as if everything fitted. }
{$F+,O+}
program Ledger;

uses
  Overlay, LedgOvr, LedgSet, LedgRep;

{$O LedgSet}
{$O LedgRep}

var
  Book: TBook;

begin
  Writeln('Ledger 1.2 (overlay buffer ', OvrGetBuf, ' bytes)');
  DefaultSetup(Book);
  AddEntry(Book, 'rent', -61000);
  AddEntry(Book, 'salary', 245000);
  AddEntry(Book, 'groceries', -18450);
  AddEntry(Book, 'electricity', -7320);
  AddEntry(Book, 'interest', 1275);
  AddEntry(Book, 'books', -4990);
  MonthReport(Book);
  CategoryReport(Book);
  Writeln('overlay loads: ', OvrLoadCount, ', result ', OvrResult);
end.
