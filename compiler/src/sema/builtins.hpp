// The table of TP standard routines (rows in builtins.def) and the argument rules ("shapes")
// that give each call its result type, independent of the syntax tree.
#pragma once

#include <span>
#include <string>
#include <string_view>

#include "sema/types.hpp"

namespace roopc::sema {

enum class Builtin {
#define BUILTIN(id, name, kind, minArgs, maxArgs, shape, cppName) id,
#include "sema/builtins.def"
};

enum class BuiltinShape {
  NumericSame,          // f(integer-or-real x): type of x (integers: the predefined kind)
  RealOfNumeric,        // f(real x): real
  RealNoArgs,           // f: real
  LongintOfReal,        // f(real x): longint
  BooleanOfInteger,     // f(integer x): boolean
  LongintOfOrdinal,     // f(ordinal x): longint
  CharOfInteger,        // f(integer x): char
  OrdinalSame,          // f(ordinal x): type of x
  IncDec,               // p(var x: ordinal [; n: integer])
  IntegerOfString,      // f(s: string): integer
  StringOfStringIntInt, // f(s: string; index, count: integer): string
  ByteOfStringString,   // f(sub, s: string): byte
  StringOfStrings,      // f(s1 [, s2, ...]: string): string
  CharOfChar,           // f(c: char): char
  WriteArgs,            // p([var f: text;] items with :w and :w:d)
  ReadArgs,             // p([var f: text;] var items)
  NoArgs,               // p  (a plain runtime call)
  ExitShape,            // Exit: return from the routine
  OptionalInteger,      // p[(n: word)]
  LoopControl,          // Break, Continue: only inside a loop
  StrProc,              // Str(x[:w[:d]], var s: string)
  ValProc,              // Val(s: string; var v: number; var code: integer)
  DeleteProc,           // Delete(var s: string; index, count: integer)
  InsertProc,           // Insert(source: string; var s: string; index: integer)
  RandomShape,          // Random: real; Random(n: word): word
  HighLow,              // High(x), Low(x) of an ordinal type, array or string (x may be a type)
  SetElement,           // Include(var s: set of T; x: T)
  AssignProc,           // Assign(var f: text; name: string)
  FileProc,             // p(var f: text)
  EofShape,             // f[(var f: text)]: boolean
  IntegerNoArgs,        // f: integer
  StringOfInteger,      // f(n: integer): string
  NewDispose,           // New(var p: ^T), Dispose(p)
  TypeOfShape,          // TypeOf(object type or instance) (check_object.cpp)
  ByteOfInteger,        // f(x: integer): byte
  IntegerSame,          // f(x: integer): type of x
  // issue 3 (check_system.cpp)
  SizeOfShape,          // SizeOf(x or T): integer, constant where the C++ size is known
  AddrShape,            // Addr(x): pointer (as @x)
  GetMemShape,          // GetMem(var p: pointer; size: word), FreeMem
  LongintNoArgs,        // f: longint
  AssignedShape,        // Assigned(p: pointer or procedural): boolean
  FillCharShape,        // FillChar(var x; count: word; value: byte or char)
  MoveShape,            // Move(const source; var dest; count: word)
  SeekShape,            // Seek(var f: file; n: longint)
  FilePosShape,         // FilePos(var f: file): longint, FileSize
  BlockShape,           // BlockRead(var f: file; var buf; count: word [; var result: word])
  StringArgProc,        // p(s: string)
  GetDirShape,          // GetDir(d: byte; var s: string)
  SetTextBufShape,      // SetTextBuf(var f: text; var buf [; size: word])
  Unsupported,          // Mark, Release: "not supported"
  MachineShape,         // Mem, Port, Seg, Ofs, Ptr, CSeg...: the DOS machine (check_dosmachine.cpp)
};

struct BuiltinInfo {
  Builtin id;
  const char *name;
  bool isFunction;
  int minArgs;
  int maxArgs; // -1: any number
  BuiltinShape shape;
  const char *cppName;
};

// Case-insensitive lookup; null when `name` is not a standard routine.
const BuiltinInfo *LookupBuiltin(std::string_view name);
const BuiltinInfo &InfoOf(Builtin id);
std::span<const BuiltinInfo> AllBuiltins();

// Result of checking a call's argument types against a routine's shape.
struct BuiltinCheck {
  const Type *result = nullptr; // the call's type (void for procedures); error on failure
  int badArg = -1;              // index of the offending argument, -1 for the call itself
  std::string message;          // empty when the call is fine
};

// Checks `args` (the TP types of the actual arguments, already computed) against `info`.
// Write/Read items and format widths are checked by the caller, which sees the syntax.
BuiltinCheck CheckBuiltinCall(const BuiltinInfo &info, std::span<const Type *const> args,
                              TypeTable &types);

// Whether argument `index` of a call to `info` must be a variable reference.
bool BuiltinArgIsVar(const BuiltinInfo &info, int index);

} // namespace roopc::sema
