#include "snbv/service/cycle_stats.hpp"

#include <gtest/gtest.h>

#include "snbv/testing/allocation_counter.hpp"

using namespace std::chrono_literals;

TEST(CycleStats, PercentilesWithinOneBin) {
  snbv::CycleStats stats(5ms);
  snbv::testing::AllocationCounter heap;
  for (int i = 0; i < 98; ++i) stats.record(1ms);
  stats.record(20ms);
  stats.record(30ms);
  const auto allocations = heap.count();
  const auto s = stats.snapshot();
  EXPECT_EQ(allocations, 0u);
  EXPECT_EQ(s.cycles, 100u);
  EXPECT_EQ(s.overruns, 2u);
  EXPECT_DOUBLE_EQ(s.max_s, 0.030);
  EXPECT_DOUBLE_EQ(s.budget_s, 0.005);
  // 1 ms lands in a bin whose upper edge is within +21 % of it.
  EXPECT_GE(s.p50_s, 0.001);
  EXPECT_LE(s.p50_s, 0.001 * 1.22);
  // The 99th of 100 cycles is the 20 ms one.
  EXPECT_GE(s.p99_s, 0.020);
  EXPECT_LE(s.p99_s, 0.020 * 1.22);
}

TEST(CycleStats, EmptyAndExtremes) {
  snbv::CycleStats stats;
  EXPECT_EQ(stats.snapshot().cycles, 0u);
  stats.record(0ns);
  stats.record(1000s);  // beyond the histogram: last bin, exact max
  const auto s = stats.snapshot();
  EXPECT_EQ(s.cycles, 2u);
  EXPECT_DOUBLE_EQ(s.max_s, 1000.0);
  EXPECT_EQ(s.overruns, 0u);  // no budget
  EXPECT_EQ(snbv::CycleStats::binOf(1000s), snbv::CycleStats::kBins - 1);
}
