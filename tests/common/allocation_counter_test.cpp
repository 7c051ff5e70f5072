#include "snbv/testing/allocation_counter.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <memory>
#include <thread>
#include <vector>

using snbv::testing::AllocationCounter;
using snbv::testing::CountScope;

namespace {
// Stores through a volatile so the compiler cannot elide the allocation it points to.
void* volatile g_sink = nullptr;
}  // namespace

TEST(AllocationCounter, IsActive) {
  EXPECT_TRUE(snbv::testing::countingActive());
}

TEST(AllocationCounter, SeesNew) {
  AllocationCounter heap;
  auto* p = new int(42);
  g_sink = p;
  EXPECT_EQ(heap.count(), 1u);
  EXPECT_GE(heap.bytes(), sizeof(int));
  delete p;
}

TEST(AllocationCounter, SeesMalloc) {
  AllocationCounter heap;
  g_sink = std::malloc(100);
  std::free(g_sink);
  EXPECT_EQ(heap.count(), 1u);
  EXPECT_EQ(heap.bytes(), 100u);
}

TEST(AllocationCounter, SeesVectorGrowth) {
  std::vector<int> v;
  v.reserve(4);
  AllocationCounter heap;
  for (int i = 0; i < 4; ++i) v.push_back(i);  // within capacity: no allocation
  EXPECT_EQ(heap.count(), 0u);
  v.push_back(4);  // growth past capacity
  g_sink = v.data();
  EXPECT_EQ(heap.count(), 1u);
}

TEST(AllocationCounter, SeesNothingInALoopThatAllocatesNothing) {
  std::vector<double> buffer(1024, 1.0);
  AllocationCounter heap;
  double sum = 0.0;
  for (int round = 0; round < 1000; ++round) {
    for (double& x : buffer) {
      x = x * 0.5 + 1.0;
      sum += x;
    }
  }
  EXPECT_GT(sum, 0.0);
  EXPECT_EQ(heap.count(), 0u);
}

TEST(AllocationCounter, ResetStartsAgain) {
  AllocationCounter heap;
  auto p = std::make_unique<int>(1);
  g_sink = p.get();
  EXPECT_EQ(heap.count(), 1u);
  heap.reset();
  EXPECT_EQ(heap.count(), 0u);
}

TEST(AllocationCounter, ThisThreadScopeIgnoresOtherThreads) {
  AllocationCounter mine(CountScope::kThisThread);
  AllocationCounter all(CountScope::kAllThreads);
  std::uint64_t other_thread_count = 0;
  std::thread worker([&] {
    AllocationCounter theirs;
    for (int i = 0; i < 10; ++i) {
      g_sink = std::malloc(8);
      std::free(g_sink);
    }
    other_thread_count = theirs.count();
  });
  worker.join();
  EXPECT_EQ(other_thread_count, 10u);
  // std::thread itself allocates its state on this thread; the worker's ten do not count.
  EXPECT_LT(mine.count(), 10u);
  EXPECT_GE(all.count(), 10u);
}
