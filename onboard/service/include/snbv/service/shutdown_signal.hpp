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

}  // namespace snbv
