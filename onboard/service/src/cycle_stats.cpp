#include "snbv/service/cycle_stats.hpp"

#include <cmath>

namespace snbv {

double CycleStats::binUpperEdge_s(int bin) noexcept {
  return 1e-6 * std::pow(10.0, static_cast<double>(bin + 1) / kBinsPerDecade);
}

int CycleStats::binOf(Duration cycle) noexcept {
  const double s = toSeconds(cycle);
  if (!(s > 1e-6)) return 0;
  const int bin = static_cast<int>(std::floor(std::log10(s / 1e-6) * kBinsPerDecade));
  if (bin < 0) return 0;
  return bin >= kBins ? kBins - 1 : bin;
}

void CycleStats::record(Duration cycle) noexcept {
  bins_[static_cast<std::size_t>(binOf(cycle))].fetch_add(1, std::memory_order_relaxed);
  cycles_.fetch_add(1, std::memory_order_relaxed);
  if (cycle > budget_) overruns_.fetch_add(1, std::memory_order_relaxed);
  if (cycle.count() > max_ns_.load(std::memory_order_relaxed)) {
    max_ns_.store(cycle.count(), std::memory_order_relaxed);  // single writer: no CAS needed
  }
}

CycleSnapshot CycleStats::snapshot() const noexcept {
  CycleSnapshot s;
  std::array<std::uint64_t, kBins> counts{};
  std::uint64_t total = 0;
  for (int i = 0; i < kBins; ++i) {
    counts[static_cast<std::size_t>(i)] = bins_[static_cast<std::size_t>(i)].load(std::memory_order_relaxed);
    total += counts[static_cast<std::size_t>(i)];
  }
  s.cycles = total;
  s.overruns = overruns_.load(std::memory_order_relaxed);
  s.max_s = toSeconds(Duration(max_ns_.load(std::memory_order_relaxed)));
  s.budget_s = budget_ == Duration::max() ? 0.0 : toSeconds(budget_);
  if (total == 0) return s;
  const auto percentile = [&](double q) {
    const auto rank = static_cast<std::uint64_t>(std::ceil(q * static_cast<double>(total)));
    std::uint64_t seen = 0;
    for (int i = 0; i < kBins; ++i) {
      seen += counts[static_cast<std::size_t>(i)];
      if (seen >= rank) return binUpperEdge_s(i);
    }
    return binUpperEdge_s(kBins - 1);
  };
  s.p50_s = std::min(percentile(0.50), s.max_s);
  s.p99_s = std::min(percentile(0.99), s.max_s);
  return s;
}

}  // namespace snbv
