#pragma once
/// Per-thread cycle statistics: cycle-time percentiles from a fixed log-scale histogram,
/// maximum, overruns against the budget. One writer (the thread itself), any number of
/// readers (telemetry); every field is atomic, so a reader sees each value whole (a
/// snapshot may mix two adjacent cycles, which is fine for monitoring). No allocation.

#include <array>
#include <atomic>
#include <cstdint>

#include "snbv/common/clock.hpp"

namespace snbv {

struct CycleSnapshot {
  std::uint64_t cycles = 0;
  std::uint64_t overruns = 0;  ///< cycles longer than the budget
  double p50_s = 0.0;          ///< median cycle time (upper edge of its histogram bin)
  double p99_s = 0.0;
  double max_s = 0.0;
  double budget_s = 0.0;
};

class CycleStats {
 public:
  /// 12 bins per decade from 1 µs to 100 s (bin edges ≈ +21 %): percentiles are accurate
  /// to one bin. Longer cycles land in the last bin; max_s stays exact.
  static constexpr int kBinsPerDecade = 12;
  static constexpr int kDecades = 8;
  static constexpr int kBins = kBinsPerDecade * kDecades;

  explicit CycleStats(Duration budget = Duration::max()) noexcept : budget_(budget) {}

  /// Writer thread. O(1), allocation-free.
  void record(Duration cycle) noexcept;
  /// Any thread.
  [[nodiscard]] CycleSnapshot snapshot() const noexcept;
  /// Upper edge [s] of histogram bin `bin`.
  [[nodiscard]] static double binUpperEdge_s(int bin) noexcept;
  [[nodiscard]] static int binOf(Duration cycle) noexcept;

 private:
  Duration budget_;
  std::array<std::atomic<std::uint64_t>, kBins> bins_{};
  std::atomic<std::uint64_t> cycles_{0};
  std::atomic<std::uint64_t> overruns_{0};
  std::atomic<std::int64_t> max_ns_{0};
};

}  // namespace snbv
