// The one file that talks to systemd (libsystemd's sd_notify).
#include <systemd/sd-daemon.h>

#include <algorithm>
#include <cstring>

#include "snbv/service/notifier.hpp"

namespace snbv {

void SystemdNotifier::send(const char* message) noexcept {
  if (::sd_notify(0, message) < 0) failures_.fetch_add(1, std::memory_order_relaxed);
}

void SystemdNotifier::ready() noexcept {
  send("READY=1");
}
void SystemdNotifier::watchdog() noexcept {
  send("WATCHDOG=1");
}
void SystemdNotifier::stopping() noexcept {
  send("STOPPING=1");
}

void SystemdNotifier::status(std::string_view text) noexcept {
  char buf[256] = "STATUS=";
  constexpr std::size_t kPrefix = 7;
  const std::size_t n = std::min(text.size(), sizeof buf - kPrefix - 1);
  std::memcpy(buf + kPrefix, text.data(), n);
  // A newline would start another assignment: the status is one line.
  std::replace(buf + kPrefix, buf + kPrefix + n, '\n', ' ');
  buf[kPrefix + n] = '\0';
  send(buf);
}

Duration SystemdNotifier::watchdogInterval() noexcept {
  std::uint64_t usec = 0;
  if (::sd_watchdog_enabled(0, &usec) <= 0) return Duration::zero();
  return std::chrono::microseconds(usec);
}

}  // namespace snbv
