#include "snbv/service/health.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "snbv/service/notifier.hpp"

using namespace std::chrono_literals;

namespace {

class RecordingNotifier final : public snbv::Notifier {
 public:
  void ready() noexcept override { messages.emplace_back("READY=1"); }
  void status(std::string_view t) noexcept override { messages.emplace_back("STATUS=" + std::string(t)); }
  void watchdog() noexcept override { messages.emplace_back("WATCHDOG=1"); }
  void stopping() noexcept override { messages.emplace_back("STOPPING=1"); }
  std::vector<std::string> messages;
};

}  // namespace

TEST(HealthMonitor, StuckThreadIsNamed) {
  snbv::ManualClock clock;
  snbv::HealthMonitor health;
  auto* mapping = health.add("mapping", 100ms, clock.now());
  auto* control = health.add("control", 50ms, clock.now());
  ASSERT_NE(mapping, nullptr);
  ASSERT_NE(control, nullptr);
  clock.advance(40ms);
  EXPECT_TRUE(health.allAlive(clock.now()));
  clock.advance(20ms);  // control silent for 60 ms > 50 ms
  EXPECT_STREQ(health.firstStuck(clock.now()), "control");
  control->ping(clock.now());
  EXPECT_TRUE(health.allAlive(clock.now()));
}

TEST(HealthMonitor, CapacityIsBounded) {
  snbv::HealthMonitor health;
  for (std::size_t i = 0; i < snbv::HealthMonitor::kMaxThreads; ++i) {
    EXPECT_NE(health.add("t", 1s, {}), nullptr);
  }
  EXPECT_EQ(health.add("one too many", 1s, {}), nullptr);
}

TEST(WatchdogFeeder, FeedsAtHalfTheIntervalWhileAllAlive) {
  snbv::ManualClock clock;
  snbv::HealthMonitor health;
  auto* t = health.add("control", 100ms, clock.now());
  RecordingNotifier notifier;
  snbv::WatchdogFeeder feeder(notifier, health, 2s);
  // Tick every 20 ms for 5 s, the thread pinging each cycle: WATCHDOG=1 every 1 s.
  for (int i = 0; i <= 250; ++i) {
    t->ping(clock.now());
    feeder.tick(clock.now());
    clock.advance(20ms);
  }
  EXPECT_EQ(feeder.sent(), 6u);  // t = 0, 1, 2, 3, 4, 5 s
  EXPECT_EQ(notifier.messages.size(), 6u);
  EXPECT_EQ(notifier.messages.front(), "WATCHDOG=1");
}

TEST(WatchdogFeeder, StuckThreadStopsTheFeeding) {
  snbv::ManualClock clock;
  snbv::HealthMonitor health;
  auto* planner = health.add("planning", 500ms, clock.now());
  RecordingNotifier notifier;
  snbv::WatchdogFeeder feeder(notifier, health, 2s);
  EXPECT_TRUE(feeder.tick(clock.now()));
  clock.advance(1s);  // planner silent for 1 s
  EXPECT_FALSE(feeder.tick(clock.now()));
  EXPECT_EQ(feeder.withheld(), 1u);
  planner->ping(clock.now());
  EXPECT_TRUE(feeder.tick(clock.now()));
}

TEST(WatchdogFeeder, NoWatchdogConfigured) {
  snbv::HealthMonitor health;
  RecordingNotifier notifier;
  snbv::WatchdogFeeder feeder(notifier, health, snbv::Duration::zero());
  EXPECT_FALSE(feeder.tick({}));
  EXPECT_TRUE(notifier.messages.empty());
}
