// TimeSyncEstimator against known clocks: a fixed offset of ±10 s, a drifting crystal,
// delayed and unanswered requests, an autopilot reboot. The protocol is MAVLink TIMESYNC as
// ArduPilot answers it (GCS_Common.cpp handle_timesync: tc1 = AP_HAL::micros64() * 1000,
// ts1 echoed); here the answers are computed from the stated "true" autopilot clock.
#include "snbv/firmware_bridge/time_sync.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <random>

namespace snbv {
namespace {

using std::chrono::milliseconds;

/// The autopilot's true clock [ns] at companion time t: offset + (1 + drift) · (t − t0).
struct TrueClock {
  double offset_s;
  double drift_ppm;
  TimePoint t0;
  [[nodiscard]] std::int64_t at(TimePoint t) const {
    const double dt = toSeconds(t - t0);
    return static_cast<std::int64_t>(
        std::llround((toSeconds(t0) + offset_s + dt * (1.0 + drift_ppm * 1e-6)) * 1e9));
  }
  [[nodiscard]] double offsetAt(TimePoint t) const {
    return static_cast<double>(at(t)) * 1e-9 - toSeconds(t);
  }
};

/// Runs `n` request/answer rounds every `period`, each with a random uplink and downlink delay
/// up to `max_delay` (asymmetric: the estimate's error is then at most max_delay / 2).
void exchange(TimeSyncEstimator& est, const TrueClock& truth, TimePoint& now, int n, Duration period,
              Duration max_delay, std::mt19937& rng) {
  std::uniform_int_distribution<std::int64_t> d(0, max_delay.count());
  for (int i = 0; i < n; ++i) {
    const std::int64_t ts1 = est.request(now);
    const TimePoint at_autopilot = now + Duration{d(rng)};
    const TimePoint back = at_autopilot + Duration{d(rng)};
    // micros64() resolution, as ArduPilot.
    ASSERT_TRUE(est.onAnswer(truth.at(at_autopilot) / 1000 * 1000, ts1, back));
    now += period;
  }
}

class TimeSyncOffset : public ::testing::TestWithParam<double> {};

TEST_P(TimeSyncOffset, TenSecondsEitherWayIsEstimatedWithinFiveMilliseconds) {
  const TrueClock truth{GetParam(), 0.0, TimePoint{std::chrono::seconds(1000)}};
  TimeSyncEstimator est;
  TimePoint now = truth.t0;
  std::mt19937 rng(7);
  EXPECT_FALSE(est.synced());
  exchange(est, truth, now, 10, milliseconds(500), milliseconds(8), rng);
  ASSERT_TRUE(est.synced());
  EXPECT_NEAR(est.stats(now).offset_s, truth.offsetAt(now), 0.005);
  // The mapping the pose samples use: an autopilot time back to the companion's clock.
  const TimePoint t = now + milliseconds(123);
  EXPECT_NEAR(toSeconds(est.toCompanion(truth.at(t)) - t), 0.0, 0.005);
}

INSTANTIATE_TEST_SUITE_P(PlusMinus, TimeSyncOffset, ::testing::Values(10.0, -10.0));

TEST(TimeSync, DriftOfFiftyPpmIsTrackedSoTheMappingStaysWithinAMillisecondAfterTenMinutes) {
  // A 50 ppm crystal gains 30 ms in 10 min: a constant offset would be 30 ms off by then.
  const TrueClock truth{3.0, 50.0, TimePoint{std::chrono::seconds(50)}};
  TimeSyncEstimator est;
  TimePoint now = truth.t0;
  std::mt19937 rng(3);
  exchange(est, truth, now, 1200, milliseconds(500), milliseconds(2), rng);
  EXPECT_NEAR(est.stats(now).drift_ppm, 50.0, 5.0);  // 32 buckets of 4 s: a 128 s baseline
  EXPECT_NEAR(est.stats(now).offset_s, truth.offsetAt(now), 0.001);
  EXPECT_NEAR(toSeconds(est.toCompanion(truth.at(now)) - now), 0.0, 0.001);
}

TEST(TimeSync, SlowAndForeignAnswersAreRefusedAndCounted) {
  TimeSyncEstimator est;  // max_rtt_s 0.1
  const TimePoint now{std::chrono::seconds(10)};
  const std::int64_t ts1 = est.request(now);
  EXPECT_FALSE(est.onAnswer(5'000'000'000, ts1, now + milliseconds(150)));  // 150 ms round trip
  EXPECT_EQ(est.stats(now).rejected_rtt, 1u);
  EXPECT_FALSE(est.onAnswer(5'000'000'000, ts1 + 17, now + milliseconds(2)));  // not our request
  EXPECT_EQ(est.stats(now).rejected_unmatched, 1u);
  EXPECT_FALSE(est.onAnswer(5'000'000'000, ts1, now - milliseconds(1)));  // answered before it was asked
  EXPECT_EQ(est.stats(now).rejected_rtt, 2u);
  EXPECT_EQ(est.stats(now).samples, 0u);
  EXPECT_FALSE(est.synced());
}

TEST(TimeSync, AnAutopilotRebootRestartsTheEstimate) {
  TrueClock truth{20.0, 0.0, TimePoint{std::chrono::seconds(100)}};
  TimeSyncEstimator est;
  TimePoint now = truth.t0;
  std::mt19937 rng(1);
  exchange(est, truth, now, 5, milliseconds(500), milliseconds(2), rng);
  ASSERT_NEAR(est.stats(now).offset_s, truth.offsetAt(now), 0.002);
  truth.offset_s = -102.5 + 0.5;  // its clock restarted near 0 at companion time ~102.5 s
  exchange(est, truth, now, 5, milliseconds(500), milliseconds(2), rng);
  EXPECT_EQ(est.stats(now).resets, 1u);
  EXPECT_NEAR(est.stats(now).offset_s, truth.offsetAt(now), 0.002);
}

// MAVLink's time_boot_ms is a uint32 of milliseconds (common.xml: LOCAL_POSITION_NED,
// ATTITUDE_QUATERNION), so it wraps after 2^32 ms = 49.7 days of autopilot uptime, while
// TIMESYNC's tc1 (int64 ns, micros64() in ArduPilot) does not. Samples on both sides of the
// wrap must map to the companion times they were taken at.
TEST(TimeSync, TimeBootMsWrapAfter49DaysMapsToConsecutiveCompanionTimes) {
  constexpr double kWrapS = 4294967.296;                                                     // 2^32 ms
  const TrueClock truth{kWrapS - 2.0 - 1000.0, 0.0, TimePoint{std::chrono::seconds(1000)}};  // wraps 2 s in
  TimeSyncEstimator est;
  TimePoint now = truth.t0;
  std::mt19937 rng(11);
  exchange(est, truth, now, 10, milliseconds(500), milliseconds(4), rng);  // 5 s: past the wrap
  ASSERT_TRUE(est.synced());
  ASSERT_GT(static_cast<double>(truth.at(now)) * 1e-9, kWrapS);
  int wrapped = 0;
  for (TimePoint t = truth.t0; t <= now; t += milliseconds(50)) {
    const auto boot_ms = static_cast<std::uint32_t>(truth.at(t) / 1000000);  // as the autopilot sends it
    wrapped += boot_ms < 5000u ? 1 : 0;
    EXPECT_NEAR(toSeconds(est.bootMsToCompanion(boot_ms, now) - t), 0.0, 0.004) << toSeconds(t - truth.t0);
  }
  EXPECT_GT(wrapped, 40) << "samples after the wrap";
  // A sample from just before the wrap, heard just after it, is still the earlier time.
  const auto last_before = static_cast<std::uint32_t>(0xFFFFFFFFu - 20u);
  EXPECT_LT(est.bootMsToCompanion(last_before, now), est.bootMsToCompanion(10u, now));
}

}  // namespace
}  // namespace snbv
