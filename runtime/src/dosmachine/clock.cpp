// The BIOS clock and the two asynchronous events of a DOS program, the timer tick and
// Ctrl-Break, delivered at safe points.
//
// The tick count at $40:$6C is the host's local time since midnight in 1/18.2 s (65536 ticks
// of the PC's 1.193182 MHz timer: 1573040 a day), refreshed whenever the program reads the
// BIOS data area. A DOS timer interrupt can strike between any two instructions; here the
// interrupt procedures hooked on $08 and $1C run at safe points: Crt and I/O calls, Delay,
// the keyboard, Mem accesses, and the loops of a program that declares interrupt procedures
// (roopc puts a poll on their back edges), once for every tick that passed since the last
// one, and the screen reaches the terminal when a tick passed. Ctrl-C (SIGINT) is int $1B
// and then int $23 at the next safe point: a hooked procedure runs; without one, TP's
// default ends the program (Halt(255)). A second Ctrl-C before that safe point ends it at
// once, so a program busy in a loop without safe points can always be stopped.
#include "machine.hpp"

#include "../state.hpp"

#include <atomic>
#include <csignal>
#include <ctime>
#include <roopl/rt/loc.hpp>
#include <unistd.h>

namespace pas::detail {
int poll_countdown = 1;
} // namespace pas::detail

namespace pas::pc {

namespace {

std::atomic<int> breaks_pending{0};
bool in_safe_point = false;
std::uint32_t last_tick = 0;
bool ticking = false;

extern "C" void on_sigint(int) {
  if (breaks_pending.fetch_add(1) >= 1) {
    // The program did not reach a safe point since the last Ctrl-C: stop it now.
    static const char msg[] = "^C\n";
    (void)!write(2, msg, sizeof msg - 1);
    _exit(255);
  }
}

/// Ticks since midnight: 1573040 in 24 hours (the BIOS's 18.2065 Hz).
std::uint32_t ticks_now() {
  std::timespec ts{};
  clock_gettime(CLOCK_REALTIME, &ts);
  std::time_t now = ts.tv_sec;
  std::tm local{};
  localtime_r(&now, &local);
  long long ns = (static_cast<long long>(local.tm_hour) * 3600 + local.tm_min * 60 + local.tm_sec) *
                     1000000000LL +
                 ts.tv_nsec;
  return static_cast<std::uint32_t>(ns / 1000 * 1573040LL / 86400000000LL);
}

} // namespace

namespace clock {
std::uint32_t ticks() { return ticks_now(); }

void refresh_bda() {
  std::uint32_t t = ticks_now();
  std::uint32_t old = peek32(kBdaTicks);
  if (t < old && old - t > 1000)
    memory()[kBdaMidnight] = 1; // past midnight since the last read
  poke32(kBdaTicks, t);
}
} // namespace clock

void clock_restart() { ticking = false; }

void init_break() {
  struct sigaction sa {};
  sa.sa_handler = on_sigint;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESTART;
  sigaction(SIGINT, &sa, nullptr);
}

void safe_point() {
  if (in_safe_point)
    return; // an interrupt procedure's own calls do not interrupt it again
  in_safe_point = true;
  if (breaks_pending.load() > 0) {
    breaks_pending.store(0);
    Regs r{};
    bool handled = call_hooked(0x1B, r);
    Regs r2{};
    handled = call_hooked(0x23, r2) || handled;
    if (!handled) {
      in_safe_point = false;
      static const char msg[] = "^C\n";
      (void)!write(2, msg, sizeof msg - 1);
      Halt(255); // TP's Ctrl-Break: the program ends, its exit procedures run
    }
  }
  std::uint32_t now = ticks_now();
  if (!ticking) {
    ticking = true;
    last_tick = now;
  }
  if (now != last_tick) {
    // Each tick since the last safe point: int $08 (the hardware tick), which calls $1C.
    std::uint32_t n = now > last_tick ? now - last_tick : 1;
    if (n > 1573040)
      n = 1;
    last_tick = now;
    poke32(kBdaTicks, now);
    for (std::uint32_t i = 0; i < n; ++i) {
      Regs r{};
      call_hooked(0x08, r);
      Regs r2{};
      call_hooked(0x1C, r2);
    }
    screen::render();
  }
  in_safe_point = false;
}

} // namespace pas::pc

namespace pas::detail {
void poll() {
  poll_countdown = 2000;
  pc::safe_point();
}
} // namespace pas::detail
