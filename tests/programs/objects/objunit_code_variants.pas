{ fpc: differs - TP's TStreamRec holds VmtLink as a word (Ofs(TypeOf(T)^)); Free Pascal's holds a pointer }
program objunit_code_variants;
{ The shapes of the three addresses the Objects unit takes: far local routines with a var
  record parameter, a const string parameter, no parameter, one declared forward, one that
  passes its own address to ForEach again (recursion), one nested two deep inside a method
  (reading the object's field and the method's local); @Unit.T.M and
  Ofs(TypeOf(Unit.T)^) with the unit named, and Ofs(TypeOf(x^)^) of an instance giving its
  type's word. }
uses Objects;
type
  TRec = record A, B: Integer; end;
  PRec = ^TRec;
  PThing = ^TThing;
  TThing = object(TObject)
    N: Integer;
    constructor Load(var S: TStream);
    procedure Store(var S: TStream);
    procedure Walk(C: PCollection);
  end;
constructor TThing.Load(var S: TStream); begin S.Read(N, 2) end;
procedure TThing.Store(var S: TStream); begin S.Write(N, 2) end;
procedure TThing.Walk(C: PCollection);
var Total: Integer;
  procedure Outer;
    procedure Inner(P: PRec); far;
    begin Inc(Total, P^.A + N) end;
  begin C^.ForEach(@Inner) end;
begin
  Total := 0; Outer; Writeln('walk ', Total);
end;
procedure Tests(C: PCollection);
var
  Hits: Integer;
  Found: Pointer;
  R: TStreamRec;
  procedure Later(P: Pointer); forward;
  function ByVar(var X: TRec): Boolean; far;
  begin ByVar := X.B > 1 end;
  function ByConstStr(const S: String): Boolean; far;
  begin ByConstStr := S = 'x' end;
  procedure NoParam; far;
  begin Inc(Hits) end;
  procedure Recurse(P: PRec); far;
  begin
    Inc(Hits);
    if Hits < 3 then C^.ForEach(@Recurse);
  end;
  procedure Later(P: Pointer);
  begin Inc(Hits, 10) end;
begin
  Hits := 0;
  Found := C^.FirstThat(@ByVar);
  Writeln('byvar ', Found <> nil);
  Found := C^.FirstThat(@ByConstStr);
  C^.ForEach(@NoParam);
  C^.ForEach(@Later);
  Writeln('hits ', Hits);
  Hits := 0;
  C^.ForEach(@Recurse);
  Writeln('recurse hits ', Hits);
  R.Load := @Objects.TCollection.Load;
  R.Store := @TThing.Store;
  R.VmtLink := Ofs(TypeOf(Objects.TCollection)^);
  R.ObjType := Ofs(TypeOf(C^)^);
  Writeln('vmt same ', R.VmtLink = R.ObjType);
end;

var C: PCollection; R1, R2: PRec; T: TThing;
begin
  C := New(PCollection, Init(4, 4));
  New(R1); R1^.A := 1; R1^.B := 2; C^.Insert(R1);
  New(R2); R2^.A := 3; R2^.B := 0; C^.Insert(R2);
  Tests(C);
  T.N := 100;
  T.Walk(C);
  C^.DeleteAll;
  Dispose(R1); Dispose(R2);
  Dispose(C, Done);
end.
