// Source locations for run-time errors, and the program's start and end (Init, Halt, RunError).
//
// `pas::Loc::current()` as a default argument captures the caller's file and line, which the
// generated C++ points at the Pascal source with `#line`. It plays the role of
// std::source_location, which clang 14 cannot provide with libstdc++ 12.
#pragma once

#include "types.hpp"

namespace pas {

struct Loc {
  const char *file = "";
  unsigned line = 0;

  static constexpr Loc current(const char *file = __builtin_FILE(),
                               unsigned line = __builtin_LINE()) {
    return Loc{file, line};
  }
};

/// Records the command line for ParamCount/ParamStr and starts the DOS machine (stack limit,
/// fault handlers, Ctrl-C); called first by the generated main(), whose line names the
/// program's file for the errors without a line.
void Init(int argc, char **argv, Loc loc = Loc::current());

/// Ends the program as TP's Halt: ExitCode := code, the exit procedures run (the ExitProc
/// chain, last installed first), every output file is flushed, and the process exits with
/// ExitCode.
[[noreturn]] void Halt(int code = 0);

/// A run-time error: ExitCode := code, ErrorAddr := the error's place, the exit procedures run,
/// then, unless one of them set ErrorAddr to nil, `Runtime error N at FILE:LINE` is printed
/// on standard output; the exit status is ExitCode.
[[noreturn]] void RunError(int code, Loc loc = Loc::current());

/// TP's ExitCode, ExitProc and ErrorAddr variables (`ExitProc := @Done` is
/// `pas::ExitProc() = reinterpret_cast<void *>(&Done);`, a `procedure` with no parameters).
integer &ExitCode();
void *&ExitProc();
void *&ErrorAddr();

/// Number of command-line parameters and the I-th of them (0 = the program's path).
int ParamCount();

} // namespace pas
