#include "snbv/service/health.hpp"

#include "snbv/service/notifier.hpp"

namespace snbv {

ThreadHealth* HealthMonitor::add(const char* name, Duration allowance, TimePoint now) noexcept {
  if (count_ == kMaxThreads) return nullptr;
  ThreadHealth& t = threads_[count_++];
  t.name = name;
  t.allowance = allowance;
  t.ping(now);
  return &t;
}

bool HealthMonitor::allAlive(TimePoint now) const noexcept {
  return firstStuck(now) == nullptr;
}

const char* HealthMonitor::firstStuck(TimePoint now) const noexcept {
  for (std::size_t i = 0; i < count_; ++i) {
    if (!threads_[i].alive(now)) return threads_[i].name;
  }
  return nullptr;
}

bool WatchdogFeeder::tick(TimePoint now) noexcept {
  if (interval_ <= Duration::zero()) return false;
  if (!first_ && now - last_ < interval_ / 2) return false;
  if (!health_.allAlive(now)) {
    ++withheld_;
    return false;
  }
  notifier_.watchdog();
  last_ = now;
  first_ = false;
  ++sent_;
  return true;
}

}  // namespace snbv
