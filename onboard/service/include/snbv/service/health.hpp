#pragma once
/// Liveness of the service's threads and the systemd watchdog that depends on it.
///
/// Each thread pings its `ThreadHealth` once per cycle. The watchdog feeder (on the
/// control or telemetry thread) sends WATCHDOG=1 at half of WATCHDOG_USEC, but only while
/// every thread has pinged within its allowance: a stuck thread stops the feeding, and
/// systemd restarts the service. Allocation-free; pings are one relaxed atomic store.

#include <array>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "snbv/common/clock.hpp"

namespace snbv {

class Notifier;

struct ThreadHealth {
  const char* name = "";
  Duration allowance{};  ///< silence longer than this means the thread is stuck
  std::atomic<std::int64_t> last_ping_ns{0};

  void ping(TimePoint now) noexcept {
    last_ping_ns.store(now.time_since_epoch().count(), std::memory_order_relaxed);
  }
  [[nodiscard]] bool alive(TimePoint now) const noexcept {
    return now.time_since_epoch().count() - last_ping_ns.load(std::memory_order_relaxed) <= allowance.count();
  }
};

class HealthMonitor {
 public:
  static constexpr std::size_t kMaxThreads = 8;

  /// Registers a thread (start-up only). Returns nullptr if kMaxThreads are registered.
  ThreadHealth* add(const char* name, Duration allowance, TimePoint now) noexcept;
  /// True when every registered thread pinged within its allowance.
  [[nodiscard]] bool allAlive(TimePoint now) const noexcept;
  /// Name of the first stuck thread, or nullptr.
  [[nodiscard]] const char* firstStuck(TimePoint now) const noexcept;
  [[nodiscard]] std::size_t size() const noexcept { return count_; }

 private:
  std::array<ThreadHealth, kMaxThreads> threads_{};
  std::size_t count_ = 0;
};

/// Feeds the systemd watchdog at half its interval while the monitor says all is well.
class WatchdogFeeder {
 public:
  /// `interval`: WATCHDOG_USEC (zero: no watchdog configured, tick() does nothing).
  WatchdogFeeder(Notifier& notifier, const HealthMonitor& health, Duration interval) noexcept
      : notifier_(notifier), health_(health), interval_(interval) {}

  /// Call often (every control cycle). Sends WATCHDOG=1 when half the interval passed since
  /// the last one and every thread is alive. Returns true when it sent one.
  bool tick(TimePoint now) noexcept;
  [[nodiscard]] std::uint64_t sent() const noexcept { return sent_; }
  [[nodiscard]] std::uint64_t withheld() const noexcept { return withheld_; }  ///< due but a thread was stuck

 private:
  Notifier& notifier_;
  const HealthMonitor& health_;
  Duration interval_;
  TimePoint last_{};
  bool first_ = true;
  std::uint64_t sent_ = 0;
  std::uint64_t withheld_ = 0;
};

}  // namespace snbv
