// Ctrl-C for the link: the SIGINT handler, the self-pipe and the watcher thread.
// The handler needs to find its Interrupt object: that one pointer (kTarget) is the only
// process-wide state of the link, as a signal handler allows nothing else.
#include "roopl/link/interrupt.hpp"

#include <csignal>
#include <fcntl.h>
#include <poll.h>
#include <unistd.h>

namespace roopl::link {
namespace {

std::atomic<Interrupt *> kTarget{nullptr};
struct sigaction previous_action;

extern "C" void OnSigint(int) {
  Interrupt *target = kTarget.load();
  if (target != nullptr && target->Watching()) {
    target->Raise();
    return;
  }
  // Nobody to stop the arm (no link yet): Ctrl-C does what it would have done, which for a
  // Pascal program is the runtime's handler (int $1B/$23, runtime/src/dosmachine/clock.cpp).
  if (!(previous_action.sa_flags & SA_SIGINFO) && previous_action.sa_handler != SIG_DFL &&
      previous_action.sa_handler != SIG_IGN && previous_action.sa_handler != nullptr) {
    previous_action.sa_handler(SIGINT);
    return;
  }
  signal(SIGINT, SIG_DFL);
  raise(SIGINT);
}

void MakePipe(int fds[2]) {
  if (pipe(fds) != 0) {
    fds[0] = fds[1] = -1;
    return;
  }
  for (int i = 0; i < 2; ++i) {
    fcntl(fds[i], F_SETFL, fcntl(fds[i], F_GETFL) | O_NONBLOCK);
    fcntl(fds[i], F_SETFD, FD_CLOEXEC);
  }
}

} // namespace

Interrupt::Interrupt() {
  MakePipe(pipe_);
  MakePipe(wake_);
}

Interrupt::~Interrupt() {
  Unwatch();
  Uninstall();
  for (int fd : {pipe_[0], pipe_[1], wake_[0], wake_[1]})
    if (fd >= 0)
      close(fd);
}

void Interrupt::Unwatch() {
  watching_ = false;
  if (!watcher_.joinable())
    return;
  if (wake_[1] >= 0) {
    char c = 'q';
    (void)!write(wake_[1], &c, 1);
  }
  watcher_.join();
  char buf[16];
  while (read(wake_[0], buf, sizeof buf) > 0) {
  }
}

void Interrupt::Raise() {
  raised_.fetch_add(1);
  if (pipe_[1] >= 0) {
    char c = 'i';
    (void)!write(pipe_[1], &c, 1); // async-signal-safe; a full pipe is already readable
  }
}

void Interrupt::Take() {
  taken_.store(raised_.load());
  char buf[64];
  if (pipe_[0] >= 0)
    while (read(pipe_[0], buf, sizeof buf) > 0) {
    }
}

bool Interrupt::Install() {
  Interrupt *expected = nullptr;
  if (!kTarget.compare_exchange_strong(expected, this))
    return expected == this;
  struct sigaction sa {};
  sa.sa_handler = OnSigint;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESTART;
  if (sigaction(SIGINT, &sa, &previous_action) != 0) {
    kTarget.store(nullptr);
    return false;
  }
  installed_ = true;
  return true;
}

void Interrupt::Uninstall() {
  if (!installed_)
    return;
  sigaction(SIGINT, &previous_action, nullptr);
  kTarget.store(nullptr);
  installed_ = false;
}

void Interrupt::Watch(std::mutex &busy, std::function<void()> on_interrupt) {
  if (watcher_.joinable() || pipe_[0] < 0 || wake_[0] < 0)
    return;
  watching_ = true;
  watcher_ = std::thread([this, &busy, on_interrupt = std::move(on_interrupt)] {
    for (;;) {
      // While an interrupt is pending but a call holds `busy`, only the wake pipe is watched
      // (20 ms steps); otherwise both pipes, without a timeout.
      const bool pending = Pending();
      pollfd fds[2] = {{wake_[0], POLLIN, 0}, {pipe_[0], POLLIN, 0}};
      int n = poll(fds, pending ? 1 : 2, pending ? 20 : -1);
      if (n > 0 && (fds[0].revents & POLLIN) != 0)
        return;
      if (!Pending())
        continue;
      std::unique_lock lock(busy, std::try_to_lock);
      if (lock.owns_lock() && Pending())
        on_interrupt(); // no call is running: the watcher stops the arm itself
      // otherwise the running call sees the interrupt through its transport
    }
  });
}

} // namespace roopl::link
