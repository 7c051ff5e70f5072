#include "snbv/service/latest.hpp"

#include <gtest/gtest.h>

#include <array>
#include <atomic>
#include <thread>

#include "snbv/testing/allocation_counter.hpp"

namespace {

struct Payload {
  std::array<std::uint64_t, 32> words{};  // all equal in a consistent value
};

TEST(Latest, ReaderSeesOnlyWholeValuesAndTheNewest) {
  snbv::Latest<Payload> latest;
  Payload p;
  EXPECT_FALSE(latest.take());
  p.words.fill(1);
  latest.publish(p);
  p.words.fill(2);
  latest.publish(p);  // supersedes 1
  ASSERT_TRUE(latest.take());
  EXPECT_EQ(latest.front().words[0], 2u);
  EXPECT_FALSE(latest.take());  // nothing newer
}

TEST(Latest, ConcurrentWriterAndReaderNeverTear) {
  snbv::Latest<Payload> latest;
  constexpr std::uint64_t kValues = 200000;
  std::atomic<bool> done{false};
  std::uint64_t torn = 0, backwards = 0, taken = 0;
  std::thread reader([&] {
    std::uint64_t last = 0;
    for (;;) {
      const bool finished = done.load(std::memory_order_acquire);
      if (!latest.take()) {
        if (finished) break;
        continue;
      }
      const Payload& v = latest.front();
      for (const auto w : v.words) torn += w != v.words[0] ? 1u : 0u;
      backwards += v.words[0] < last ? 1u : 0u;
      last = v.words[0];
      ++taken;
    }
  });
  snbv::testing::AllocationCounter heap;
  for (std::uint64_t i = 1; i <= kValues; ++i) {
    latest.back().words.fill(i);
    latest.publish();
  }
  const auto allocations = heap.count();
  done.store(true, std::memory_order_release);
  reader.join();
  EXPECT_EQ(torn, 0u);
  EXPECT_EQ(backwards, 0u);
  EXPECT_GT(taken, 0u);
  EXPECT_EQ(allocations, 0u);
}

}  // namespace
