// SystemTimeMap: system-time stamps (ROS 2 headers, camera drivers) on the steady clock and
// back, with injected clocks and with the real ones.
#include "snbv/common/system_time.hpp"

#include <gtest/gtest.h>

#include <chrono>

namespace snbv {
namespace {

using namespace std::chrono_literals;

TEST(SystemTimeMap, MapsBothWaysAndFollowsAStepOfTheSystemClockButNotItsJitter) {
  ManualClock steady{TimePoint{100s}};
  ManualClock system{TimePoint{1'700'000'000s}};
  SystemTimeMap map(steady, &system);
  EXPECT_EQ(map.offset(), Duration{1'700'000'000s - 100s});
  const TimePoint sys_stamp = system.now() - 250ms;  // a frame stamped a quarter second ago
  EXPECT_EQ(map.toSteady(sys_stamp), steady.now() - 250ms);
  EXPECT_EQ(map.toSystem(map.toSteady(sys_stamp)), sys_stamp);
  // 100 µs of slew: below the hysteresis, the mapping stays put (a stamp maps the same twice).
  system.advance(100us);
  EXPECT_FALSE(map.refresh());
  EXPECT_EQ(map.toSteady(sys_stamp), steady.now() - 250ms);
  // NTP steps the system clock by 2 s: followed at the next refresh.
  system.advance(2s);
  EXPECT_TRUE(map.refresh());
  EXPECT_EQ(map.adjustments(), 1u);
  EXPECT_EQ(map.toSteady(system.now()), steady.now());
}

TEST(SystemTimeMap, TheRealClocksAgreeWithinAMillisecond) {
  SteadyClock steady;
  SystemTimeMap map(steady);
  const auto sys = std::chrono::system_clock::now().time_since_epoch();
  const TimePoint mapped = map.toSteady(TimePoint{std::chrono::duration_cast<Duration>(sys)});
  EXPECT_NEAR(toSeconds(mapped - steady.now()), 0.0, 1e-3);
  EXPECT_NEAR(toSeconds(map.systemNow().time_since_epoch()),
              toSeconds(std::chrono::duration_cast<Duration>(sys)), 1.0);
}

}  // namespace
}  // namespace snbv
