#pragma once
/// The service manager's notification protocol (sd_notify): READY=1 once the service and
/// maps are up, STATUS= with mode and target, WATCHDOG=1, STOPPING=1. `SystemdNotifier`
/// talks to $NOTIFY_SOCKET through libsystemd; without that variable (run by hand) every
/// call is a no-op. The formatting buffer is fixed: no allocation.

#include <atomic>
#include <cstdint>
#include <string_view>

#include "snbv/common/clock.hpp"

namespace snbv {

class Notifier {
 public:
  virtual ~Notifier() = default;
  virtual void ready() noexcept = 0;
  virtual void status(std::string_view text) noexcept = 0;
  virtual void watchdog() noexcept = 0;
  virtual void stopping() noexcept = 0;
};

class SystemdNotifier final : public Notifier {
 public:
  void ready() noexcept override;
  void status(std::string_view text) noexcept override;
  void watchdog() noexcept override;
  void stopping() noexcept override;

  /// WATCHDOG_USEC for this process (zero when the unit sets no WatchdogSec=).
  [[nodiscard]] static Duration watchdogInterval() noexcept;
  /// Notifications that could not be sent (socket errors).
  [[nodiscard]] std::uint64_t failures() const noexcept { return failures_.load(std::memory_order_relaxed); }

 private:
  void send(const char* message) noexcept;
  std::atomic<std::uint64_t> failures_{0};  // any thread may notify (sd_notify is thread-safe)
};

}  // namespace snbv
