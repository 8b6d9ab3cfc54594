{ REPORT.INC - the body of LEDGER }
begin
  Balance := 0;
  Book('Opening balance', 12550);
  Book('Stamps', -340);
  Book('Club dues (6)', 3000);
  Book('Hall rent', -4500);
  Book('Raffle', 2275);
  Writeln('  #  Entry                 Amount   Balance');
  PrintAll;
  Writeln('Entries: ', NEntries, ', closing balance ', Pounds(Balance));
end.
--- changes ---
  91-10-02  raffle entry added
  91-11-14  "Pounds" moved to LEDGIO { so the club's other programs can use it
