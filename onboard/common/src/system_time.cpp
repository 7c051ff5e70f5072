#include "snbv/common/system_time.hpp"

namespace snbv {

SystemTimeMap::SystemTimeMap(const Clock& steady, const Clock* system, Duration hysteresis) noexcept
    : steady_(steady), system_(system), hysteresis_(hysteresis) {
  offset_ns_.store(measure().count(), std::memory_order_relaxed);
}

TimePoint SystemTimeMap::systemNow() const noexcept {
  if (system_ != nullptr) return system_->now();
  return TimePoint(std::chrono::duration_cast<Duration>(std::chrono::system_clock::now().time_since_epoch()));
}

Duration SystemTimeMap::measure() const noexcept {
  // The tightest of three brackets (a preemption inside one widens only that one).
  Duration best_width = Duration::max();
  Duration best{};
  for (int i = 0; i < 3; ++i) {
    const TimePoint a = steady_.now();
    const TimePoint s = systemNow();
    const TimePoint b = steady_.now();
    if (b - a < best_width) {
      best_width = b - a;
      best = s - (a + (b - a) / 2);
    }
  }
  return best;
}

bool SystemTimeMap::refresh() noexcept {
  const Duration now = measure();
  const Duration old{offset_ns_.load(std::memory_order_relaxed)};
  const Duration moved = now > old ? now - old : old - now;
  if (moved <= hysteresis_) return false;
  offset_ns_.store(now.count(), std::memory_order_relaxed);
  adjustments_.fetch_add(1, std::memory_order_relaxed);
  return true;
}

}  // namespace snbv
