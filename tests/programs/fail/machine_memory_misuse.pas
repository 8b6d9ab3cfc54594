{ error-at: 12, 13, 14, 15, 16, 17 }
{ The PC's memory arrays and segment functions used the wrong way: Mem takes one index
  written segment:offset, Seg and Ofs need a variable (or a routine), Ptr two words, and
  segment:offset is no index of an ordinary array. }
program MachineMemoryMisuse;

var
  B: Byte;
  W: Word;
  Table: array[0..9] of Byte;
begin
  B := Mem[$B800];
  W := MemW($40, $17);
  W := Seg(5);
  W := Ofs(W + 1);
  B := Table[1:2];
  W := Seg(Ptr($B800));
end.
