// Program start and end: Init, Halt, RunError, ExitCode, ParamCount, ParamStr.
#include "dosmachine/machine.hpp"
#include "state.hpp"

#include <roopl/rt/loc.hpp>
#include <roopl/rt/strings.hpp>
#include <roopl/rt/text.hpp>

#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace pas {

namespace detail {
SystemState &system_state() {
  static SystemState state;
  return state;
}
} // namespace detail

void Init(int argc, char **argv, Loc loc) {
  auto &st = detail::system_state();
  st.argc = argc;
  st.argv = argv;
  // TextRec's view of the standard files: TP's 128-byte buffer of their own
  for (Text *t : {&Input, &Output}) {
    t->tp_.text.BufSize = 128;
    t->tp_.text.BufPtr = &t->tp_.text.Buffer;
  }
  // The DOS machine's start: the segments of the program's data and stack, the stack limit
  // and the fault handlers (no signal ends the program), Ctrl-C as int $1B/$23.
  char top;
  pc::set_program_file(loc.file);
  pc::init_segments(&top);
  pc::init_guard(&top);
  pc::init_break();
  if (pc::memory_exists()) // a unit's initialization used it before the command line was known
    pc::fill_program_areas(argc, argv);
}

namespace {
/// TP's exit sequence: the ExitProc chain, the flush, the run-time error message, the exit.
[[noreturn]] void terminate() {
  auto &st = detail::system_state();
  while (st.exit_proc) {
    auto proc = reinterpret_cast<void (*)()>(st.exit_proc);
    st.exit_proc = nullptr; // an exit procedure re-installs the previous one if there is one
    proc();
  }
  detail::flush_all_output();
  pc::screen::restore_terminal();
  if (st.error_addr) {
    // A fault the signal handlers caught has no line (guard.cpp).
    if (st.error_line != 0)
      std::printf("Runtime error %d at %s:%u\n", st.exit_code, st.error_file, st.error_line);
    else if (*st.error_file)
      std::printf("Runtime error %d at %s\n", st.exit_code, st.error_file);
    else
      std::printf("Runtime error %d\n", st.exit_code);
    std::fflush(stdout);
  }
  std::exit(st.exit_code & 0xFF);
}
} // namespace

void Halt(int code) {
  detail::system_state().exit_code = static_cast<std::int16_t>(code);
  terminate();
}

void RunError(int code, Loc loc) {
  auto &st = detail::system_state();
  st.exit_code = static_cast<std::int16_t>(code);
  st.error_file = loc.file ? loc.file : "";
  st.error_line = loc.line;
  st.error_addr = &st.error_line;
  terminate();
}

integer &ExitCode() { return detail::system_state().exit_code; }
void *&ExitProc() { return detail::system_state().exit_proc; }
void *&ErrorAddr() { return detail::system_state().error_addr; }

int ParamCount() {
  int argc = detail::system_state().argc;
  return argc > 0 ? argc - 1 : 0;
}

string ParamStr(long long i) {
  const auto &st = detail::system_state();
  string r{};
  if (i < 0 || i >= st.argc || !st.argv || !st.argv[i])
    return r;
  const char *a = st.argv[i];
  int n = static_cast<int>(std::strlen(a));
  r.assign(StrArg(reinterpret_cast<const Char *>(a), n));
  return r;
}

} // namespace pas
