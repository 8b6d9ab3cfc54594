// No signal ends a Pascal program: the stack limit behind pas::StackCheck (error 202), the
// nil check behind pas::Deref (error 216), and, for what checked code cannot see, handlers on
// an alternate stack that turn SIGSEGV and SIGBUS into run-time error 216 (202 when the fault
// is at the end of the stack) and SIGFPE into 200; a failed C++ allocation (New) is 203;
// SIGPIPE is ignored, so a write to a closed pipe is I/O error 101. Every one of these goes
// through RunError: exit procedures, the flush of every output file, the message.
//
// In sanitizer builds the fault handlers are left to AddressSanitizer (whose reports say more);
// the stack and nil checks work the same there.
#include "machine.hpp"

#include "../state.hpp"

#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <new>
#include <pthread.h>
#include <sys/mman.h>
#include <unistd.h>

namespace pas::detail {
std::uintptr_t stack_limit = 0;
} // namespace pas::detail

namespace pas::pc {

namespace {

constexpr std::uintptr_t kMargin = 256 * 1024; // room for the exit path after error 202
std::uintptr_t stack_lo = 0;
const char *program_file = "";
volatile sig_atomic_t fault_code = 216;

[[noreturn]] void fault_error(int code) {
  detail::stack_limit = 0; // the exit path runs on the alternate stack
  RunError(code, Loc{program_file, 0});
}

extern "C" void on_alarm(int) { _exit(fault_code); }

extern "C" void on_fault(int sig, siginfo_t *info, void *) {
  static volatile sig_atomic_t in_fault = 0;
  int code = 216;
  if (sig == SIGFPE) {
    code = 200;
  } else {
    auto a = reinterpret_cast<std::uintptr_t>(info->si_addr);
    if (stack_lo && a + (16u << 20) >= stack_lo && a < stack_lo + kMargin)
      code = 202;
  }
  if (in_fault)
    _exit(code);
  in_fault = 1;
  fault_code = code;
  // The exit path is not async-signal-safe (stdio, exit procedures): if the fault left a lock
  // held, the alarm still ends the program with the error's status.
  signal(SIGALRM, on_alarm);
  alarm(5);
  fault_error(code);
}

void install_fault_handlers() {
#if !defined(__SANITIZE_ADDRESS__) && !defined(ROOPL_NO_FAULT_HANDLERS)
  static void *alt = nullptr;
  constexpr std::size_t kAltSize = 256 * 1024;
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
#endif
}

void out_of_memory() { RunError(203, Loc{program_file, 0}); }

bool stopping = false;

} // namespace

void init_guard(void *stack_top) {
  pthread_attr_t attr;
  if (pthread_getattr_np(pthread_self(), &attr) == 0) {
    void *addr = nullptr;
    std::size_t size = 0;
    if (pthread_attr_getstack(&attr, &addr, &size) == 0 && addr && size > 0) {
      stack_lo = reinterpret_cast<std::uintptr_t>(addr);
      std::uintptr_t margin = size / 4 < kMargin ? size / 4 : kMargin;
      detail::stack_limit = stack_lo + margin;
    }
    pthread_attr_destroy(&attr);
  }
  (void)stack_top;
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

void stack_overflow(Loc loc) {
  // Leave the exit path (exit procedures, the flush, the message) room to run.
  stack_limit = pc::stack_lo + 16 * 1024;
  RunError(202, loc);
}

void nil_dereference(Loc loc) { RunError(216, loc); }

} // namespace pas::detail
