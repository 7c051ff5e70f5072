#include "snbv/common/clock.hpp"

namespace snbv {

TimePoint SteadyClock::now() const noexcept {
  return TimePoint(std::chrono::duration_cast<Duration>(std::chrono::steady_clock::now().time_since_epoch()));
}

bool SteadyClock::waitUntil(TimePoint t) noexcept {
  std::unique_lock lock(mutex_);
  while (!cancelled_) {
    const TimePoint n = now();
    if (n >= t) return true;
    cv_.wait_for(lock, t - n);
  }
  return false;
}

void SteadyClock::cancelWaits() noexcept {
  {
    std::lock_guard lock(mutex_);
    cancelled_ = true;
  }
  cv_.notify_all();
}

void SteadyClock::resetCancel() noexcept {
  std::lock_guard lock(mutex_);
  cancelled_ = false;
}

TimePoint ManualClock::now() const noexcept {
  return TimePoint(Duration(now_ns_.load(std::memory_order_acquire)));
}

bool ManualClock::waitUntil(TimePoint t) noexcept {
  std::unique_lock lock(mutex_);
  cv_.wait(lock, [&] { return cancelled_ || now() >= t; });
  return !cancelled_;
}

void ManualClock::cancelWaits() noexcept {
  {
    std::lock_guard lock(mutex_);
    cancelled_ = true;
  }
  cv_.notify_all();
}

void ManualClock::resetCancel() noexcept {
  std::lock_guard lock(mutex_);
  cancelled_ = false;
}

void ManualClock::advance(Duration d) noexcept {
  if (d <= Duration::zero()) return;
  advanceTo(now() + d);
}

void ManualClock::advanceTo(TimePoint t) noexcept {
  {
    // Under the mutex so that a waiter cannot test the time and then miss the wake-up.
    std::lock_guard lock(mutex_);
    const std::int64_t target = t.time_since_epoch().count();
    if (target > now_ns_.load(std::memory_order_relaxed)) {
      now_ns_.store(target, std::memory_order_release);
    }
  }
  cv_.notify_all();
}

Duration Deadline::remaining() const noexcept {
  if (clock_ == nullptr) return Duration::max();
  const Duration left = at_ - clock_->now();
  return left > Duration::zero() ? left : Duration::zero();
}

}  // namespace snbv
