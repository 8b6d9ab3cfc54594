{ fpc: differs - int $10, $16, $1A, $11, $12 through Intr on the DOS machine; FPC on Unix has none }
{ The BIOS services a program without Crt used to work the screen, the keyboard and the
  clock: int $10 sets the video mode, places the cursor, writes a character with an attribute
  several times, reads it back, scrolls a window; int $16 reads the shift flags and asks
  whether a key waits; int $1A gives the tick count and the real-time clock in BCD; int $11 and
  $12 the equipment word and the memory size. Everything is read first and printed after, since
  what the program prints goes onto the same screen. }
program BiosServices;

uses Dos;

var
  R: Registers;
  Mode, Columns, Row, Col, CharAt, AttrAt, Star1, Star3, StarAttr, Scrolled: Byte;
  Flags: Byte;
  KeyWaits: Boolean;
  Key, Equipment, MemoryKb: Word;
  Ticks: Longint;
  Hour, Minute, Second, S100: Word;
  RtcAgrees: Boolean;

function FromBcd(B: Byte): Integer;
begin
  FromBcd := (B shr 4) * 10 + (B and 15);
end;

begin
  R.AH := $0F;
  Intr($10, R);
  Mode := R.AL;
  Columns := R.AH;
  R.AX := $0003; { mode 3: 80x25 colour text, the screen cleared }
  Intr($10, R);
  R.AH := $02;
  R.BH := 0;
  R.DH := 5;
  R.DL := 10;
  Intr($10, R);
  R.AH := $09;
  R.AL := Ord('*');
  R.BH := 0;
  R.BL := $4E; { yellow on red }
  R.CX := 3;
  Intr($10, R);
  R.AH := $03;
  R.BH := 0;
  Intr($10, R);
  Row := R.DH;
  Col := R.DL;
  R.AH := $08;
  R.BH := 0;
  Intr($10, R);
  CharAt := R.AL;
  AttrAt := R.AH;
  Star1 := Mem[$B800:(5 * 80 + 10) * 2];
  Star3 := Mem[$B800:(5 * 80 + 12) * 2];
  StarAttr := Mem[$B800:(5 * 80 + 12) * 2 + 1];
  R.AX := $0601; { scroll rows 4..5 up by one line: row 5 moves to row 4 }
  R.BH := $07;
  R.CX := $0400;
  R.DX := $054F;
  Intr($10, R);
  Scrolled := Mem[$B800:(4 * 80 + 11) * 2];
  R.AH := $02;
  Intr($16, R);
  Flags := R.AL;
  R.AH := $01;
  Intr($16, R);
  KeyWaits := R.Flags and FZero = 0;
  Key := R.AX;
  R.AH := $00;
  Intr($1A, R);
  Ticks := Longint(R.CX) shl 16 + R.DX;
  R.AH := $02;
  Intr($1A, R);
  GetTime(Hour, Minute, Second, S100);
  RtcAgrees := (FromBcd(R.CH) = Hour) and (Abs(FromBcd(R.CL) * 60 + FromBcd(R.DH) -
    (Minute * 60 + Second)) <= 2);
  Intr($11, R);
  Equipment := R.AX;
  Intr($12, R);
  MemoryKb := R.AX;

  R.AX := $0003;
  Intr($10, R); { a clean screen for the report }
  Writeln('video mode ', Mode, ', ', Columns, ' columns');
  Writeln('cursor after the writes: row ', Row, ' column ', Col, ' (it does not move)');
  Writeln('at the cursor: ', Chr(CharAt), ' attribute ', AttrAt);
  Writeln('video memory: ', Chr(Star1), Chr(Star3), ' attribute ', StarAttr);
  Writeln('after the scroll, row 4: ', Chr(Scrolled));
  Writeln('shift flags: ', Flags, ' (NumLock on)');
  Writeln('a key waits at the end of the input: ', KeyWaits, ', Ctrl-Z: ', Key = $2C1A);
  Writeln('ticks agree with $40:$6C: ', Abs(Ticks - MemL[$40:$6C]) <= 1);
  Writeln('the real-time clock agrees with GetTime: ', RtcAgrees);
  Writeln('equipment: coprocessor ', Equipment and 2 <> 0, ', 80x25 colour ',
    Equipment and $30 = $20, '; memory ', MemoryKb, ' KB');
end.
