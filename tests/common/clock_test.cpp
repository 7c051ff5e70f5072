#include "snbv/common/clock.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <thread>

using namespace std::chrono_literals;

TEST(SteadyClock, MovesForward) {
  snbv::SteadyClock clock;
  const auto a = clock.now();
  const auto b = clock.now();
  EXPECT_LE(a, b);
}

TEST(SteadyClock, WaitUntilPastTimeReturnsAtOnce) {
  snbv::SteadyClock clock;
  EXPECT_TRUE(clock.waitUntil(clock.now() - 1s));
}

TEST(SteadyClock, CancelWakesAWaiter) {
  snbv::SteadyClock clock;
  std::atomic<int> result{-1};
  std::thread waiter([&] { result = clock.waitUntil(clock.now() + 1h) ? 1 : 0; });
  clock.cancelWaits();
  waiter.join();
  EXPECT_EQ(result.load(), 0);
  clock.resetCancel();
  EXPECT_TRUE(clock.waitUntil(clock.now()));
}

TEST(ManualClock, OnlyMovesWhenAdvanced) {
  snbv::ManualClock clock;
  EXPECT_EQ(clock.now().time_since_epoch(), 0ns);
  clock.advance(10ms);
  EXPECT_EQ(clock.now().time_since_epoch(), 10ms);
  clock.advance(-5ms);  // never backwards
  EXPECT_EQ(clock.now().time_since_epoch(), 10ms);
  clock.advanceTo(snbv::TimePoint(5ms));
  EXPECT_EQ(clock.now().time_since_epoch(), 10ms);
  clock.advanceTo(snbv::TimePoint(25ms));
  EXPECT_EQ(clock.now().time_since_epoch(), 25ms);
}

TEST(ManualClock, WaiterWakesExactlyWhenTimeIsReached) {
  snbv::ManualClock clock;
  std::atomic<bool> woke{false};
  std::atomic<std::int64_t> woke_at_ns{-1};
  std::thread waiter([&] {
    EXPECT_TRUE(clock.waitUntil(snbv::TimePoint(100ms)));
    woke_at_ns = clock.now().time_since_epoch().count();
    woke = true;
  });
  clock.advance(50ms);
  // The waiter cannot have woken: time is short of its deadline (it may not even have
  // started waiting yet, which is fine either way).
  EXPECT_FALSE(woke.load());
  clock.advance(50ms);
  waiter.join();
  EXPECT_TRUE(woke.load());
  EXPECT_EQ(woke_at_ns.load(), std::chrono::nanoseconds(100ms).count());
}

TEST(ManualClock, CancelReleasesWaiters) {
  snbv::ManualClock clock;
  std::atomic<int> result{-1};
  std::thread waiter([&] { result = clock.waitUntil(snbv::TimePoint(1h)) ? 1 : 0; });
  clock.cancelWaits();
  waiter.join();
  EXPECT_EQ(result.load(), 0);
}

TEST(Deadline, ExpiresOnItsClock) {
  snbv::ManualClock clock;
  const auto d = snbv::Deadline::after(clock, 20ms);
  EXPECT_FALSE(d.expired());
  EXPECT_EQ(d.remaining(), 20ms);
  clock.advance(15ms);
  EXPECT_FALSE(d.expired());
  EXPECT_EQ(d.remaining(), 5ms);
  clock.advance(5ms);
  EXPECT_TRUE(d.expired());
  EXPECT_EQ(d.remaining(), 0ns);
}

TEST(Deadline, NeverDoesNotExpire) {
  const auto d = snbv::Deadline::never();
  EXPECT_TRUE(d.isNever());
  EXPECT_FALSE(d.expired());
  EXPECT_EQ(d.remaining(), snbv::Duration::max());
}

TEST(Clock, SecondsConversions) {
  EXPECT_DOUBLE_EQ(snbv::toSeconds(1500ms), 1.5);
  EXPECT_EQ(snbv::fromSeconds(0.25), 250ms);
}
