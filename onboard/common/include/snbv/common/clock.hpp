#pragma once
/// Time for the whole system comes from an injected `Clock`.
///
/// On the vehicle it is `SteadyClock` (CLOCK_MONOTONIC). In SIL it is `ManualClock`: time
/// moves only when the harness advances it, so missions run in lockstep and the same seed
/// gives the same result. Nothing sleeps to synchronise; loops wait for a time point
/// through `Clock::waitUntil`, which on a manual clock returns once the harness has
/// advanced time that far (or the wait is cancelled).

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <mutex>

namespace snbv {

/// Tag clock for snbv's time points: nanoseconds since an arbitrary, per-clock epoch.
struct ClockTime {
  using rep = std::int64_t;
  using period = std::nano;
  using duration = std::chrono::nanoseconds;
  using time_point = std::chrono::time_point<ClockTime, duration>;
  static constexpr bool is_steady = true;
};
using Duration = std::chrono::nanoseconds;
using TimePoint = ClockTime::time_point;

/// Seconds as double, for logs and metrics.
[[nodiscard]] constexpr double toSeconds(Duration d) noexcept {
  return std::chrono::duration<double>(d).count();
}
[[nodiscard]] constexpr double toSeconds(TimePoint t) noexcept {
  return toSeconds(t.time_since_epoch());
}
[[nodiscard]] constexpr Duration fromSeconds(double s) noexcept {
  return std::chrono::duration_cast<Duration>(std::chrono::duration<double>(s));
}

class Clock {
 public:
  virtual ~Clock() = default;
  /// Current time. Thread-safe, allocation-free, never goes backwards.
  [[nodiscard]] virtual TimePoint now() const noexcept = 0;
  /// Blocks the calling thread until now() >= t or cancelWaits() is called.
  /// Returns true when t was reached, false when cancelled.
  virtual bool waitUntil(TimePoint t) noexcept = 0;
  /// Wakes every waiter; they (and later waits) return false until resetCancel().
  virtual void cancelWaits() noexcept = 0;
  virtual void resetCancel() noexcept = 0;
};

/// CLOCK_MONOTONIC through std::chrono::steady_clock.
class SteadyClock final : public Clock {
 public:
  [[nodiscard]] TimePoint now() const noexcept override;
  bool waitUntil(TimePoint t) noexcept override;
  void cancelWaits() noexcept override;
  void resetCancel() noexcept override;

 private:
  std::mutex mutex_;
  std::condition_variable cv_;
  bool cancelled_ = false;
};

/// Time that moves only when told to (SIL lockstep, tests). Starts at `start`.
class ManualClock final : public Clock {
 public:
  explicit ManualClock(TimePoint start = TimePoint{}) noexcept : now_ns_(start.time_since_epoch().count()) {}

  [[nodiscard]] TimePoint now() const noexcept override;
  bool waitUntil(TimePoint t) noexcept override;
  void cancelWaits() noexcept override;
  void resetCancel() noexcept override;

  /// Moves time forward by `d` (negative durations are ignored: time never goes back)
  /// and wakes the waiters whose time has come.
  void advance(Duration d) noexcept;
  /// Sets time to `t` if it is later than now.
  void advanceTo(TimePoint t) noexcept;

 private:
  std::atomic<std::int64_t> now_ns_;
  std::mutex mutex_;
  std::condition_variable cv_;
  bool cancelled_ = false;
};

/// A point in time by which a piece of work must finish, read against one clock.
/// Cheap to copy; `Deadline::never()` does not expire.
class Deadline {
 public:
  Deadline() noexcept = default;
  Deadline(const Clock& clock, TimePoint at) noexcept : clock_(&clock), at_(at) {}
  static Deadline after(const Clock& clock, Duration d) noexcept { return {clock, clock.now() + d}; }
  static Deadline never() noexcept { return {}; }

  [[nodiscard]] bool isNever() const noexcept { return clock_ == nullptr; }
  [[nodiscard]] bool expired() const noexcept { return clock_ != nullptr && clock_->now() >= at_; }
  /// Time left (zero once expired; Duration::max() for never).
  [[nodiscard]] Duration remaining() const noexcept;
  [[nodiscard]] TimePoint at() const noexcept { return at_; }

 private:
  const Clock* clock_ = nullptr;
  TimePoint at_{};
};

}  // namespace snbv
