{ error-at: 10 }
program AsmAbsolute;
var
  Counter: integer;
  Alias: integer absolute Counter;  { an overlay: accepted }

begin
  Counter := 1;
  Writeln(Alias);
  asm
    mov ax, 1
  end;
end.
