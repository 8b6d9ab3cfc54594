{ fpc: differs - Free Pascal's real is an 8-byte double, so its matrix is 128 bytes, not 96 }
{ Taught locations kept in a `file of matrix`, as ROOPL cells kept them on DOS: the program
  teaches three frames, composes them with the unit's algebra, saves each frame's location^
  in the file, reads them back into fresh frames and compares. The file holds TP's bytes:
  96 bytes a matrix (16 six-byte reals), which the raw view of the first record shows. }
program TaughtFile;

uses roopl;

const
  FileName = 'TAUGHT.DAT';
  Deg = 3.14159265358979 / 180;

type
  RawRecord = array[0..95] of byte;

var
  Taught: file of matrix;
  Raw: file;
  Bytes: RawRecord;
  Base, Tool, Grip, Back: frame;
  Stored: array[1..3] of frame;
  M: matrix;
  i, Got: integer;
  px, py, pz, fi, theta, psi: real;
  Seg: segment;

procedure Show(const Title: string; var F: frame);
begin
  Writeln(Title);
  F.WriteLocation;
end;

begin
  Base.Create(400, 0, 300, 0, 90 * Deg, 0);
  Tool.Create(0, 0, 120, 0, 0, 0);
  Grip.Create(0, 0, 0, 0, 0, 0);
  Grip.Copy(Base);
  Grip.RightMultiply(Tool);
  Show('Grip = Base * Tool', Grip);

  Assign(Taught, FileName);
  Rewrite(Taught);
  Write(Taught, Base.location^);
  Write(Taught, Tool.location^);
  Write(Taught, Grip.location^);
  Writeln('Records: ', FileSize(Taught), ', matrix is ', SizeOf(matrix), ' bytes');
  Close(Taught);

  { read back into fresh frames }
  Reset(Taught);
  for i := 1 to 3 do
  begin
    Stored[i].Create(0, 0, 0, 0, 0, 0);
    Read(Taught, Stored[i].location^);
  end;
  Seek(Taught, 1);
  Read(Taught, M);
  Writeln('Record 1, element [3, 4]: ', M[3, 4]:0:2);
  Close(Taught);
  Writeln('Base same: ', Stored[1].Equal(Base), ', Tool same: ', Stored[2].Equal(Tool),
    ', Grip same: ', Stored[3].Equal(Grip));

  { the same composition on the stored frames, and back again }
  Back.Create(0, 0, 0, 0, 0, 0);
  Back.Copy(Stored[1]);
  Back.RightMultiply(Stored[2]);
  Writeln('Recomposed equals Grip: ', Back.Equal(Grip));
  Back.Invert;
  Back.LeftMultiply(Grip);
  Show('Grip^-1 * Grip', Back);

  { a location element written by the program is what the algebra reads }
  Stored[2].location^[3, 4] := 60;
  Back.Copy(Stored[1]);
  Back.RightMultiply(Stored[2]);
  Seg.Create(0, 0, 0, 0, 0, 0, PTP_JointInterpolated_NoSensors, 0);
  Seg.location^ := Back.location^;
  Seg.Homogeneous_to_Euler(px, py, pz, fi, theta, psi);
  Writeln('Half tool: ', px:0:2, ' ', py:0:2, ' ', pz:0:2, ' theta ', theta / Deg:0:2);

  { the raw bytes of record 0: element [1, 1] is cos(90 deg), about 0; [1, 4] is 400 }
  Assign(Raw, FileName);
  Reset(Raw, 1);
  BlockRead(Raw, Bytes, SizeOf(Bytes), Got);
  Writeln('Raw bytes read: ', Got);
  Write('Element [1, 4]:');
  for i := 18 to 23 do
    Write(' ', Bytes[i]);
  Writeln;
  Write('Element [4, 4]:');
  for i := 90 to 95 do
    Write(' ', Bytes[i]);
  Writeln;
  Close(Raw);
  Erase(Raw);
end.
