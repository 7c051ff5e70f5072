#include "snbv/service/shutdown_signal.hpp"

#include <poll.h>
#include <signal.h>
#include <sys/signalfd.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cstring>
#include <ctime>

namespace snbv {

static_assert(sizeof(sigset_t) <= 128, "sigset_t fits the opaque buffer");

ShutdownSignal::ShutdownSignal() noexcept {
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGTERM);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGHUP);
  sigset_t old;
  if (pthread_sigmask(SIG_BLOCK, &set, &old) != 0) return;
  std::memcpy(old_mask_, &old, sizeof old);
  fd_ = ::signalfd(-1, &set, SFD_CLOEXEC | SFD_NONBLOCK);
}

ShutdownSignal::~ShutdownSignal() {
  if (fd_ >= 0) ::close(fd_);
  sigset_t old;
  std::memcpy(&old, old_mask_, sizeof old);
  pthread_sigmask(SIG_SETMASK, &old, nullptr);
}

int ShutdownSignal::wait(Duration timeout) noexcept {
  if (fd_ < 0) return 0;
  pollfd p{fd_, POLLIN, 0};
  const auto ms = std::chrono::duration_cast<std::chrono::milliseconds>(timeout).count();
  if (::poll(&p, 1, static_cast<int>(std::clamp<long long>(ms, 0, 60000))) <= 0) return 0;
  signalfd_siginfo info{};
  if (::read(fd_, &info, sizeof info) != static_cast<ssize_t>(sizeof info)) return 0;
  return static_cast<int>(info.ssi_signo);
}

namespace {

std::atomic<int> g_fatal_signal{0};
std::atomic<bool> g_fatal_hold_sent{false};
std::atomic<long long> g_fatal_wait_ns{0};
static_assert(std::atomic<int>::is_always_lock_free && std::atomic<bool>::is_always_lock_free &&
                  std::atomic<long long>::is_always_lock_free,
              "the signal handler uses lock-free atomics only");

void say(const char* text) noexcept {
  std::size_t n = 0;
  while (text[n] != '\0') ++n;
  const ssize_t w = ::write(2, text, n);  // async-signal-safe; nothing to do if it fails
  (void)w;
}

extern "C" void onFatalSignal(int signo) {
  // SA_RESETHAND: the default action is back already; a second fatal signal on another
  // thread meanwhile kills the process at once.
  int none = 0;
  if (g_fatal_signal.compare_exchange_strong(none, signo)) {
    say(signo == SIGQUIT ? "snbv_onboard: SIGQUIT: commanding a hold before exiting\n"
                         : "snbv_onboard: SIGABRT: commanding a hold before exiting\n");
    const long long wait_ns = g_fatal_wait_ns.load();
    const timespec step{0, 5'000'000};
    for (long long waited = 0; waited < wait_ns && !g_fatal_hold_sent.load(); waited += step.tv_nsec) {
      ::nanosleep(&step, nullptr);
    }
    say(g_fatal_hold_sent.load()
            ? "snbv_onboard: hold sent by the control thread\n"
            : "snbv_onboard: no hold from the control thread (stuck or no vehicle state)\n");
  }
  // Blocked while this handler runs: delivered, with the default action, when it returns.
  ::raise(signo);
}

}  // namespace

void installFatalSignalHold(Duration wait) noexcept {
  g_fatal_wait_ns.store(std::chrono::duration_cast<std::chrono::nanoseconds>(wait).count());
  struct sigaction sa {};
  sa.sa_handler = onFatalSignal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = static_cast<int>(SA_RESETHAND);
  ::sigaction(SIGQUIT, &sa, nullptr);
  ::sigaction(SIGABRT, &sa, nullptr);
}

int fatalSignalPending() noexcept {
  return g_fatal_signal.load(std::memory_order_acquire);
}

void acknowledgeFatalHold() noexcept {
  g_fatal_hold_sent.store(true, std::memory_order_release);
}

void keepFatalSignalsOffThisThread() noexcept {
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGQUIT);
  sigaddset(&set, SIGABRT);
  pthread_sigmask(SIG_BLOCK, &set, nullptr);
}

}  // namespace snbv
