// No signal ends a Pascal program. Handlers on an alternate stack turn SIGSEGV and SIGBUS into
// run-time error 202 when the fault lies at the end of the stack (unbounded recursion: TP's
// {$S+} stack overflow, found without a check at every call) and 216 otherwise (a wild
// pointer; nil is caught before, by pas::Deref), SIGFPE into 200; a failed allocation is 203;
// SIGPIPE is ignored, so a write to a closed pipe is I/O error 101. Every one goes through
// RunError: the exit procedures, the flush of every output file, the message.
//
// The line: the program is compiled with line tables (-g1), which GCC's libbacktrace reads
// from inside the handler (it allocates with mmap, as a signal handler may). The stack is
// unwound through the signal frame to the innermost frame of Pascal code: for 202 the message
// names the heading of that routine (the routine whose call found no stack left, as TP
// reported the overflow at a routine's entry), for 216 the line it was executing. Without
// libbacktrace or line tables the message names the program's file only.
//
// Sanitizer builds install the same handlers: AddressSanitizer lets a program's own SIGSEGV
// handler take over.
#include "machine.hpp"

#include "../state.hpp"

#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <new>
#include <pthread.h>
#include <strings.h>
#include <sys/mman.h>
#include <unistd.h>

#if defined(ROOPL_HAVE_BACKTRACE)
#include <backtrace.h>
#endif

namespace pas::pc {

namespace {

std::uintptr_t stack_lo = 0;
const char *program_file = "";
volatile sig_atomic_t fault_code = 216;

#if defined(ROOPL_HAVE_BACKTRACE)
backtrace_state *bt_state = nullptr;

void bt_error(void *, const char *, int) {}

/// A file of Pascal source: what the generated code's #line directives name.
bool pascal_file(const char *f) {
  if (!f)
    return false;
  const char *dot = std::strrchr(f, '.');
  if (!dot)
    return false;
  return strcasecmp(dot, ".pas") == 0 || strcasecmp(dot, ".inc") == 0 ||
         strcasecmp(dot, ".pp") == 0;
}

struct Found {
  std::uintptr_t pc = 0;
  const char *file = nullptr;
  int line = 0;
};

/// The file as the #line directive names it: roopc build records the compiler's folder as ".".
const char *as_written(const char *file) {
  return std::strncmp(file, "./", 2) == 0 ? file + 2 : file;
}

int first_pascal_frame(void *data, std::uintptr_t pc, const char *file, int line, const char *) {
  auto *f = static_cast<Found *>(data);
  if (!pascal_file(file) || line <= 0)
    return 0; // go on
  f->pc = pc;
  f->file = as_written(file);
  f->line = line;
  return 1;
}

void symbol_start(void *data, std::uintptr_t, const char *, std::uintptr_t start, std::uintptr_t) {
  *static_cast<std::uintptr_t *>(data) = start;
}

int first_line(void *data, std::uintptr_t, const char *file, int line, const char *) {
  auto *f = static_cast<Found *>(data);
  if (pascal_file(file) && line > 0) {
    f->file = as_written(file);
    f->line = line;
  }
  return 1; // the outermost inlined frame comes last; the first answer is the routine itself
}
#endif

/// The Pascal place of the fault: the innermost Pascal frame's line, or (heading) the line of
/// the routine that frame is in.
Loc fault_place(bool heading) {
#if defined(ROOPL_HAVE_BACKTRACE)
  if (bt_state) {
    Found f;
    backtrace_full(bt_state, 0, first_pascal_frame, bt_error, &f);
    if (f.file) {
      if (heading) {
        std::uintptr_t start = 0;
        backtrace_syminfo(bt_state, f.pc, symbol_start, bt_error, &start);
        if (start) {
          Found h;
          backtrace_pcinfo(bt_state, start, first_line, bt_error, &h);
          if (h.file)
            return Loc{h.file, static_cast<unsigned>(h.line)};
        }
      }
      return Loc{f.file, static_cast<unsigned>(f.line)};
    }
  }
#else
  (void)heading;
#endif
  return Loc{program_file, 0};
}

extern "C" void on_alarm(int) { _exit(fault_code); }

extern "C" void on_fault(int sig, siginfo_t *info, void *) {
  static volatile sig_atomic_t in_fault = 0;
  int code = 216;
  if (sig == SIGFPE) {
    code = 200;
  } else {
    auto a = reinterpret_cast<std::uintptr_t>(info->si_addr);
    // below the stack's lowest page (the guard gap) or in its last pages
    if (stack_lo && a + (64u << 20) >= stack_lo && a < stack_lo + 64 * 1024)
      code = 202;
  }
  if (in_fault)
    _exit(code); // a fault while reporting one
  in_fault = 1;
  fault_code = code;
  // The exit path is not async-signal-safe (stdio, exit procedures): if the fault left a lock
  // held, the alarm still ends the program with the error's status.
  signal(SIGALRM, on_alarm);
  alarm(10);
  RunError(code, fault_place(code == 202));
}

void install_fault_handlers() {
  static void *alt = nullptr;
  constexpr std::size_t kAltSize = 1 << 20; // libbacktrace, the exit procedures, the flush
  if (!alt) {
    alt = mmap(nullptr, kAltSize, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (alt == MAP_FAILED) {
      alt = nullptr;
      return;
    }
    stack_t ss{};
    ss.ss_sp = alt;
    ss.ss_size = kAltSize;
    sigaltstack(&ss, nullptr);
  }
  struct sigaction sa {};
  sa.sa_sigaction = on_fault;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_SIGINFO | SA_ONSTACK | SA_NODEFER;
  sigaction(SIGSEGV, &sa, nullptr);
  sigaction(SIGBUS, &sa, nullptr);
  sigaction(SIGFPE, &sa, nullptr);
}

void out_of_memory() { RunError(203, Loc{program_file, 0}); }

bool stopping = false;

} // namespace

void init_guard(void *stack_top) {
  (void)stack_top;
  pthread_attr_t attr;
  if (pthread_getattr_np(pthread_self(), &attr) == 0) {
    void *addr = nullptr;
    std::size_t size = 0;
    if (pthread_attr_getstack(&attr, &addr, &size) == 0 && addr && size > 0)
      stack_lo = reinterpret_cast<std::uintptr_t>(addr);
    pthread_attr_destroy(&attr);
  }
#if defined(ROOPL_HAVE_BACKTRACE)
  bt_state = backtrace_create_state(nullptr, 1, bt_error, nullptr);
#endif
  install_fault_handlers();
  std::signal(SIGPIPE, SIG_IGN);
  std::set_new_handler(out_of_memory);
}

void set_program_file(const char *file) { program_file = file ? file : ""; }
Loc program_loc() { return Loc{program_file, 0}; }

[[noreturn]] void stop(int status, const std::string &message) {
  if (stopping)
    _exit(status);
  stopping = true;
  std::fflush(stdout);
  std::fprintf(stderr, "roopl: %s\n", message.c_str());
  std::fflush(stderr);
  Halt(status);
}

} // namespace pas::pc

namespace pas::detail {
void nil_dereference(Loc loc) { RunError(216, loc); }
} // namespace pas::detail
