#pragma once
/// SIGTERM, SIGINT and SIGHUP as a file descriptor (signalfd): no work happens in a
/// signal handler. SIGHUP reloads nothing: it stops the service like SIGTERM (hold, save
/// the map, exit 0), since a terminal hang-up or a `systemctl kill -s HUP` must not
/// lose the map. Construct it in main() before any thread starts: it blocks the signals in
/// the calling thread, and threads created afterwards inherit the mask, so the signals
/// stay pending for the signalfd. The main thread then waits on wait().

#include "snbv/common/clock.hpp"

namespace snbv {

class ShutdownSignal {
 public:
  ShutdownSignal() noexcept;  ///< blocks SIGTERM/SIGINT/SIGHUP in this thread, opens the signalfd
  ~ShutdownSignal();          ///< closes it and restores the previous mask
  ShutdownSignal(const ShutdownSignal&) = delete;
  ShutdownSignal& operator=(const ShutdownSignal&) = delete;

  [[nodiscard]] bool valid() const noexcept { return fd_ >= 0; }
  /// Blocks up to `timeout` (real time). Returns the signal number received, or 0.
  int wait(Duration timeout) noexcept;

 private:
  int fd_ = -1;
  unsigned char old_mask_[128] = {};  // sigset_t, kept opaque so no system header leaks
};

/// SIGQUIT and SIGABRT: a stuck thread's abort(), `kill -QUIT`, or systemd's watchdog
/// timeout (systemd.service(5), WatchdogSec=: the service is terminated with SIGABRT, or
/// WatchdogSignal=). The process still dies of the signal (core dump kept), but first the
/// vehicle is told to hold if the control thread is alive: the handler (async-signal-safe:
/// atomics, write(2), nanosleep(2)) raises a flag, the control thread sees it at its next
/// cycle, streams a hold where the vehicle is and acknowledges, and the handler waits for
/// that at most `wait`, then restores the default action and re-raises the signal.
/// The control thread keeps both signals blocked (keepFatalSignalsOffThisThread), so a
/// signal sent to the process is handled by another thread while it sends the hold.
/// Call once in main(), before the threads start.
void installFatalSignalHold(Duration wait) noexcept;
/// The fatal signal being handled (SIGQUIT, SIGABRT), 0 when none. Any thread, lock-free.
[[nodiscard]] int fatalSignalPending() noexcept;
/// The control thread: the hold has been handed to the link; the process may die now.
void acknowledgeFatalHold() noexcept;
/// Blocks SIGQUIT and SIGABRT in the calling thread (the control thread, at its start).
void keepFatalSignalsOffThisThread() noexcept;

}  // namespace snbv
