{ fpc: differs - Free Pascal's -Mtp keeps its own sizes (real is 8 bytes, extended 16 on x86-64, records aligned unless packed) }
{ SizeOf of every kind of type, as Turbo Pascal 7 lays them out: records and arrays packed
  without padding, real 6 bytes, extended 10, enumerations 1 byte up to 256 values, subranges
  the size of the smallest type holding them, string[N] N+1, sets the bytes spanning their
  range. Pointers and procedural values are 8 bytes here (TP: 4), the one difference; the
  lines that hold one say so. }
program Sizes;

type
  Color = (Red, Green, Blue);
  Big = (c0, c1, c2, c3, c4, c5, c6, c7, c8, c9, c10, c11, c12, c13, c14, c15, c16, c17, c18, c19, c20, c21, c22, c23, c24, c25, c26, c27, c28, c29, c30, c31, c32, c33, c34, c35, c36, c37, c38, c39, c40, c41, c42, c43, c44, c45, c46, c47, c48, c49, c50, c51, c52, c53, c54, c55, c56, c57, c58, c59, c60, c61, c62, c63, c64, c65, c66, c67, c68, c69, c70, c71, c72, c73, c74, c75, c76, c77, c78, c79, c80, c81, c82, c83, c84, c85, c86, c87, c88, c89, c90, c91, c92, c93, c94, c95, c96, c97, c98, c99, c100, c101, c102, c103, c104, c105, c106, c107, c108, c109, c110, c111, c112, c113, c114, c115, c116, c117, c118, c119, c120, c121, c122, c123, c124, c125, c126, c127, c128, c129, c130, c131, c132, c133, c134, c135, c136, c137, c138, c139, c140, c141, c142, c143, c144, c145, c146, c147, c148, c149, c150, c151, c152, c153, c154, c155, c156, c157, c158, c159, c160, c161, c162, c163, c164, c165, c166, c167, c168, c169, c170, c171, c172, c173, c174, c175, c176, c177, c178, c179, c180, c181, c182, c183, c184, c185, c186, c187, c188, c189, c190, c191, c192, c193, c194, c195, c196, c197, c198, c199, c200, c201, c202, c203, c204, c205, c206, c207, c208, c209, c210, c211, c212, c213, c214, c215, c216, c217, c218, c219, c220, c221, c222, c223, c224, c225, c226, c227, c228, c229, c230, c231, c232, c233, c234, c235, c236, c237, c238, c239, c240, c241, c242, c243, c244, c245, c246, c247, c248, c249, c250, c251, c252, c253, c254, c255, c256, c257, c258, c259, c260, c261, c262, c263, c264, c265, c266, c267, c268, c269, c270, c271, c272, c273, c274, c275, c276, c277, c278, c279, c280, c281, c282, c283, c284, c285, c286, c287, c288, c289, c290, c291, c292, c293, c294, c295, c296, c297, c298, c299);
  Digit = 0..9;
  Small = -1..200;
  ByteRange = 0..200;
  WordRange = 0..60000;
  LongRange = 0..70000;
  Lower = 'a'..'z';
  Hue = Green..Blue;
  Name = string[10];
  Line = string;
  Bits = set of 0..7;
  Chars = set of char;
  Mid = set of 3..20;
  Colors = set of Color;
  Scores = array[1..10] of integer;
  Reals = array[1..3] of real;
  Matrix = array[1..4, 1..4] of real;
  Board = array[Color, 'a'..'h'] of boolean;
  Part = record
    Id: integer;
    Name: string[10];
    Weight: real;
    InStock: boolean;
    Count: longint;
    Color: Color;
    Sizes: set of 1..40;
    Code: array[1..2] of char;
  end;
  PackedPart = packed record
    Id: integer;
    Name: string[10];
    Weight: real;
    InStock: boolean;
    Count: longint;
    Color: Color;
    Sizes: set of 1..40;
    Code: array[1..2] of char;
  end;
  Shape = record
    Tag: byte;
    case Kind: Color of
      Red: (Radius: real);
      Green: (Width, Height: integer);
      Blue: (Raw: array[0..9] of byte);
  end;
  Overlay = record
    case integer of
      0: (R: real);
      1: (B: array[0..5] of byte);
  end;
  Mixed = record
    A: shortint;
    B: word;
    C: single;
    D: double;
    E: extended;
    F: comp;
  end;
  Parts = array[1..5] of Part;
  TPoint = object
    X, Y: integer;
    procedure Move(DX, DY: integer);
  end;
  TCircle = object(TPoint)
    R: real;
  end;
  PNode = ^TNode;
  TNode = record
    Value: integer;
    Next: PNode;
  end;
  TProc = procedure(X: integer);

procedure TPoint.Move(DX, DY: integer);
begin
  X := X + DX;
  Y := Y + DY;
end;

var
  P: Part;
  S: Shape;
  Items: Parts;

begin
  Writeln('integer ', SizeOf(integer), ', word ', SizeOf(word), ', shortint ', SizeOf(shortint),
    ', byte ', SizeOf(byte), ', longint ', SizeOf(longint));
  Writeln('char ', SizeOf(char), ', boolean ', SizeOf(boolean));
  Writeln('real ', SizeOf(real), ', single ', SizeOf(single), ', double ', SizeOf(double),
    ', extended ', SizeOf(extended), ', comp ', SizeOf(comp));
  Writeln('enumerations: 3 values ', SizeOf(Color), ', 300 values ', SizeOf(Big));
  Writeln('subranges: 0..9 ', SizeOf(Digit), ', -1..200 ', SizeOf(Small), ', 0..200 ',
    SizeOf(ByteRange), ', 0..60000 ', SizeOf(WordRange), ', 0..70000 ', SizeOf(LongRange),
    ', ''a''..''z'' ', SizeOf(Lower), ', Green..Blue ', SizeOf(Hue));
  Writeln('strings: string[10] ', SizeOf(Name), ', string ', SizeOf(Line));
  Writeln('sets: of 0..7 ', SizeOf(Bits), ', of char ', SizeOf(Chars), ', of 3..20 ',
    SizeOf(Mid), ', of Color ', SizeOf(Colors), ', of 1..40 ', SizeOf(P.Sizes));
  Writeln('arrays: 10 integers ', SizeOf(Scores), ', 3 reals ', SizeOf(Reals),
    ', 4x4 reals ', SizeOf(Matrix), ', [Color, ''a''..''h''] of boolean ', SizeOf(Board));
  Writeln('records: Part ', SizeOf(Part), ', packed ', SizeOf(PackedPart), ', a variable ',
    SizeOf(P), ', 5 of them ', SizeOf(Parts), ' = ', SizeOf(Items));
  Writeln('variant records: Shape ', SizeOf(Shape), ' (', SizeOf(S), '), Overlay ',
    SizeOf(Overlay), ', Mixed ', SizeOf(Mixed));
  Writeln('objects: TPoint ', SizeOf(TPoint), ', TCircle ', SizeOf(TCircle));
  Writeln('with pointers (8 bytes here, TP: 4): pointer ', SizeOf(pointer), ', PNode ',
    SizeOf(PNode), ', TProc ', SizeOf(TProc));
end.
