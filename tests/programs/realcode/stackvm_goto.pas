{ fpc: same }
{ STACKVM.PAS - a tiny stack machine for the robot cell's sequencing
  language, as written by someone who learned on assembler: the
  interpreter loop is a label, each instruction ends with "goto Next", and
  the loop instructions jump backwards inside the same block.  Programs are
  typed constants of opcode/argument pairs. }
program StackVM;

label
  Next, Halted, Trap;

type
  Op = (opPush, opAdd, opSub, opMul, opDup, opSwap, opJz, opJmp, opPrint, opDec, opHalt);
  Instr = record
    Code: Op;
    Arg: integer;
  end;

const
  { counts down from 5 and prints the squares }
  Prog1: array[0..11] of Instr = (
    (Code: opPush; Arg: 5),
    (Code: opDup; Arg: 0),
    (Code: opJz; Arg: 10),
    (Code: opDup; Arg: 0),
    (Code: opDup; Arg: 0),
    (Code: opMul; Arg: 0),
    (Code: opPrint; Arg: 0),
    (Code: opDec; Arg: 0),
    (Code: opJmp; Arg: 1),
    (Code: opHalt; Arg: 0),
    (Code: opPrint; Arg: 0),
    (Code: opHalt; Arg: 0));
  { underflows its stack }
  Prog2: array[0..3] of Instr = (
    (Code: opPush; Arg: 2),
    (Code: opAdd; Arg: 0),
    (Code: opPrint; Arg: 0),
    (Code: opHalt; Arg: 0));

var
  Stack: array[1..16] of integer;
  SP, PC, Steps: integer;
  T: integer;

procedure Run(const P: array of Instr; const Name: string);
label
  Next, Done, Fault;
var Msg: string[20];
begin
  Writeln(Name, ':');
  SP := 0; PC := 0; Steps := 0;
Next:
  Inc(Steps);
  if (PC < 0) or (PC > High(P)) then begin Msg := 'pc out of range'; goto Fault; end;
  with P[PC] do
  begin
    Inc(PC);
    case Code of
      opPush: begin Inc(SP); Stack[SP] := Arg; end;
      opAdd, opSub, opMul:
        begin
          if SP < 2 then begin Msg := 'stack underflow'; goto Fault; end;
          case Code of
            opAdd: Stack[SP - 1] := Stack[SP - 1] + Stack[SP];
            opSub: Stack[SP - 1] := Stack[SP - 1] - Stack[SP];
            opMul: Stack[SP - 1] := Stack[SP - 1] * Stack[SP];
          end;
          Dec(SP);
        end;
      opDup: begin Inc(SP); Stack[SP] := Stack[SP - 1]; end;
      opSwap: begin T := Stack[SP]; Stack[SP] := Stack[SP - 1]; Stack[SP - 1] := T; end;
      opJz: begin
              if Stack[SP] = 0 then PC := Arg;
              Dec(SP);
            end;
      opJmp: PC := Arg;
      opPrint: begin Writeln('  ', Stack[SP]); Dec(SP); end;
      opDec: Dec(Stack[SP]);
      opHalt: goto Done;
    end;
  end;
  goto Next;
Fault:
  Writeln('  fault at ', PC - 1, ': ', Msg);
Done:
  Writeln('  ', Steps, ' steps, stack depth ', SP);
end;

begin
  Run(Prog1, 'squares');
  Run(Prog2, 'broken');
  goto Halted;
Trap:
  Writeln('never');
Halted:
  Writeln('all programs run');
end.
