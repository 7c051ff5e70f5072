#include "snbv/common/spsc_ring.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <thread>

#include "snbv/testing/allocation_counter.hpp"

TEST(SpscRing, CapacityRoundsUpToPowerOfTwo) {
  snbv::SpscRing<int> ring(5);
  EXPECT_EQ(ring.capacity(), 8u);
}

TEST(SpscRing, FifoOrderAndFullIsCounted) {
  snbv::SpscRing<int> ring(4);
  snbv::testing::AllocationCounter heap;
  for (int i = 0; i < 4; ++i) EXPECT_TRUE(ring.tryPush(i));
  EXPECT_FALSE(ring.tryPush(99));  // full: refused, not overwritten
  EXPECT_EQ(ring.rejected(), 1u);
  EXPECT_EQ(ring.size(), 4u);
  EXPECT_EQ(ring.highWater(), 4u);
  int out = -1;
  for (int i = 0; i < 4; ++i) {
    ASSERT_TRUE(ring.tryPop(out));
    EXPECT_EQ(out, i);
  }
  EXPECT_FALSE(ring.tryPop(out));
  EXPECT_EQ(heap.count(), 0u);
}

TEST(SpscRing, WrapsAround) {
  snbv::SpscRing<int> ring(2);
  int out = 0;
  for (int i = 0; i < 100; ++i) {
    ASSERT_TRUE(ring.tryPush(i));
    ASSERT_TRUE(ring.tryPop(out));
    ASSERT_EQ(out, i);
  }
  EXPECT_EQ(ring.rejected(), 0u);
}

TEST(SpscRing, TwoThreadsLoseNothing) {
  constexpr std::uint64_t kItems = 200000;
  snbv::SpscRing<std::uint64_t> ring(64);
  std::uint64_t pushed_retries = 0;
  std::thread producer([&] {
    for (std::uint64_t i = 1; i <= kItems; ++i) {
      while (!ring.tryPush(i)) {
        ++pushed_retries;
        std::this_thread::yield();
      }
    }
  });
  std::uint64_t expected = 1;
  std::uint64_t sum = 0;
  std::uint64_t v = 0;
  while (expected <= kItems) {
    if (ring.tryPop(v)) {
      ASSERT_EQ(v, expected);  // in order, nothing lost, nothing duplicated
      sum += v;
      ++expected;
    } else {
      std::this_thread::yield();
    }
  }
  producer.join();
  EXPECT_EQ(sum, kItems * (kItems + 1) / 2);
  EXPECT_EQ(ring.rejected(), pushed_retries);  // every refused push was counted
}
