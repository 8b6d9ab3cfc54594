{ fpc: same }
{ MENU.PAS - a command table for a text menu.  The table holds untyped
  pointers (one table for every kind of command, as in the original
  assembler version); a procedural variable is pointed at an entry with
  "@Cmd := Table[I]", tested with "@Cmd = nil", compared with the address
  of a routine, and saved and restored through its own address @@Cmd. }
program Menu;

type
  Command = procedure(Arg: integer);

var
  Table: array['A'..'F'] of Pointer;
  Cmd, Saved: Command;
  Where: ^Pointer;
  Total: longint;
  Keys: string;
  K: integer;

procedure AddCmd(Arg: integer); far;
begin
  Total := Total + Arg;
  Writeln('  add ', Arg, ' -> ', Total);
end;

procedure MulCmd(Arg: integer); far;
begin
  Total := Total * Arg;
  Writeln('  mul ', Arg, ' -> ', Total);
end;

procedure ClearCmd(Arg: integer); far;
begin
  Total := 0;
  Writeln('  clear');
end;

procedure Install(Key: char; P: Pointer);
begin
  Table[Key] := P;
end;

procedure Run(Key: char; Arg: integer);
begin
  @Cmd := Table[UpCase(Key)];
  if @Cmd = nil then
    Writeln('  ', Key, ': no such command')
  else
  begin
    if @Cmd = @ClearCmd then Writeln('  (clearing, was ', Total, ')');
    Cmd(Arg);
  end;
end;

begin
  for K := Ord('A') to Ord('F') do Table[Chr(K)] := nil;
  Install('A', @AddCmd);
  Install('B', @MulCmd);
  Install('C', @ClearCmd);
  Total := 0;
  Keys := 'aabXcab';
  for K := 1 to Length(Keys) do
    if UpCase(Keys[K]) in ['A'..'F'] then Run(Keys[K], K + 1)
    else Writeln('  ', Keys[K], ': not a menu key');
  { Saved := Cmd through the variables' own addresses }
  Where := @@Saved;
  Where^ := @Cmd;
  if @Saved = @AddCmd then Writeln('saved command is Add');
  Saved(100);
  @Cmd := nil;
  if @Cmd = nil then Writeln('command cleared');
  if Assigned(Saved) then Writeln('saved one still set');
end.
