#include "snbv/common/fixed_pool.hpp"

#include <gtest/gtest.h>

#include <array>
#include <vector>

#include "snbv/testing/allocation_counter.hpp"

namespace {

struct Block {
  explicit Block(int v = 0) : value(v) { ++alive; }
  ~Block() { --alive; }
  Block(const Block&) = delete;
  Block& operator=(const Block&) = delete;
  int value;
  std::array<float, 64> payload{};
  static inline int alive = 0;
};

}  // namespace

TEST(FixedPool, ExhaustionIsCountedNotThrown) {
  snbv::FixedPool<Block> pool(2);
  snbv::testing::AllocationCounter heap;
  ASSERT_NE(pool.create(1), nullptr);
  ASSERT_NE(pool.create(2), nullptr);
  EXPECT_EQ(pool.create(3), nullptr);
  EXPECT_TRUE(pool.full());
  EXPECT_EQ(pool.stats().exhausted, 1u);
  EXPECT_EQ(heap.count(), 0u);
}

TEST(FixedPool, DestroyedSlotsAreReused) {
  snbv::FixedPool<Block> pool(3);
  Block* a = pool.create(1);
  Block* b = pool.create(2);
  const auto b_index = pool.indexOf(b);
  pool.destroy(b);
  EXPECT_EQ(pool.size(), 1u);
  EXPECT_FALSE(pool.isAlive(b_index));
  Block* c = pool.create(3);
  EXPECT_EQ(pool.indexOf(c), b_index);  // LIFO free list
  EXPECT_EQ(c->value, 3);
  EXPECT_EQ(a->value, 1);
  EXPECT_EQ(pool.stats().high_water, 2u);
}

TEST(FixedPool, ObjectsAreConstructedAndDestroyed) {
  Block::alive = 0;
  {
    snbv::FixedPool<Block> pool(4);
    Block* a = pool.create(1);
    (void)pool.create(2);
    EXPECT_EQ(Block::alive, 2);
    pool.destroy(a);
    EXPECT_EQ(Block::alive, 1);
  }
  EXPECT_EQ(Block::alive, 0);  // the pool's destructor destroys what is left
}

TEST(FixedPool, IndexOfRejectsForeignPointers) {
  snbv::FixedPool<Block> pool(2);
  Block outside;
  EXPECT_EQ(pool.indexOf(&outside), snbv::FixedPool<Block>::kNoIndex);
  Block* a = pool.create();
  EXPECT_EQ(pool.at(pool.indexOf(a)), a);
}

TEST(FixedPool, ChurnNeverAllocatesAndKeepsCountsExact) {
  snbv::FixedPool<Block> pool(64);
  std::vector<Block*> live;
  live.reserve(64);
  snbv::testing::AllocationCounter heap;
  unsigned state = 12345;
  for (int step = 0; step < 10000; ++step) {
    state = state * 1103515245u + 12345u;
    if ((state >> 16) % 3 != 0 && live.size() < 64) {
      Block* b = pool.create(step);
      ASSERT_NE(b, nullptr);
      live.push_back(b);
    } else if (!live.empty()) {
      const std::size_t i = (state >> 8) % live.size();
      pool.destroy(live[i]);
      live[i] = live.back();
      live.pop_back();
    }
    ASSERT_EQ(pool.size(), live.size());
  }
  EXPECT_EQ(heap.count(), 0u);
  EXPECT_LE(pool.stats().high_water, 64u);
}

TEST(FixedPool, ZeroCapacityRefusesEverything) {
  snbv::FixedPool<Block> pool(0);
  EXPECT_EQ(pool.create(), nullptr);
  EXPECT_EQ(pool.stats().exhausted, 1u);
}
