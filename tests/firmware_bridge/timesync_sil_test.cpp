// The companion's clock mapping end to end: AutopilotLink <-> emulated bus <-> the emulated
// ArduPilot, whose clock (time_boot_ms, TIMESYNC) is offset by ±10 s from the companion's and
// drifts 40 ppm. ArduPilot answers TIMESYNC requests with tc1 = micros64() * 1000 and ts1
// echoed (GCS_Common.cpp handle_timesync); the link estimates the offset from the answers and
// stamps every LOCAL_POSITION_NED / ATTITUDE_QUATERNION in its own clock. Lockstep on a
// ManualClock with 1 ms ticks (a round trip of one tick: ±0.5 ms of asymmetry).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "fake_vehicle.hpp"
#include "snbv/firmware_bridge/autopilot_link.hpp"
#include "snbv/firmware_bridge/emulated_bus.hpp"
#include "snbv/firmware_bridge/pose_history.hpp"
#include "snbv/sim_autopilot/emulated_autopilot.hpp"
#include "temp_dir.hpp"

namespace snbv {
namespace {

using std::chrono::milliseconds;
constexpr Duration kTick = milliseconds(1);

struct Samples final : PoseSampleSink {
  struct P {
    TimePoint t;
    Eigen::Vector3d p;
  };
  std::vector<P> positions;
  int attitudes = 0;
  void onPosition(TimePoint t, const Eigen::Vector3d& p) noexcept override { positions.push_back({t, p}); }
  void onAttitude(TimePoint, const Eigen::Quaterniond&) noexcept override { ++attitudes; }
};

class TimesyncSil : public ::testing::TestWithParam<double> {
 protected:
  testing::TempDir dir;
  ManualClock clock{TimePoint{std::chrono::seconds(100)}};
};

TEST_P(TimesyncSil, AutopilotClockTenSecondsOffIsMappedWithinFiveMillisecondsAndPosesAreStampedRight) {
  const double offset_s = GetParam();  // autopilot − companion at the autopilot's start
  ASSERT_TRUE(dir.ok());
  EmulatedBusHub hub{dir.file("hub")};
  EmulatedBusPort companion_port{clock, dir.file("hub"), dir.file("companion")};
  EmulatedBusPort autopilot_port{clock, dir.file("hub"), dir.file("autopilot")};
  ASSERT_TRUE(hub.open().isOk());
  for (auto* p : {&companion_port, &autopilot_port}) {
    ASSERT_TRUE(p->open().isOk());
    p->setLockstepHub(&hub);
  }
  LinkConfig lc;
  AutopilotLink link(lc, companion_port, clock);
  Samples samples;
  link.setPoseSampleSink(&samples);
  sim::AutopilotConfig ac;
  // Its clock reads (companion time + offset_s) at its first spin (companion time 100 s).
  ac.boot_clock_offset_s = 100.0 + offset_s;
  ac.clock_drift_ppm = 40.0;
  testing::FakeVehicle vehicle;
  sim::EmulatedAutopilot ap(ac, autopilot_port, clock, vehicle);
  // The vehicle's x encodes the time the autopilot read it: a sample's stamp can be checked.
  const auto tick = [&] {
    link.spinOnce();
    vehicle.s.p_W_B.x() = toSeconds(clock.now()) - 100.0;
    ap.spinOnce();
    clock.advance(kTick);
  };
  for (int i = 0; i < 10000; ++i) tick();  // 10 s

  const TimeSyncStats ts = link.timeSync().stats(clock.now());
  ASSERT_TRUE(link.timeSync().synced());
  EXPECT_GE(ts.samples, 15u);  // 2 Hz for 10 s, less the time to first contact
  EXPECT_EQ(ts.rejected_rtt + ts.rejected_unmatched, 0u);
  EXPECT_EQ(ap.stats().timesync_answered, ts.requests);
  // True offset now: its clock = 100 + offset + (t − 100)(1 + 40e-6) against t.
  const double t = toSeconds(clock.now());
  const double truth_s = 100.0 + offset_s + (t - 100.0) * (1.0 + 40e-6) - t;
  EXPECT_NEAR(ts.offset_s, truth_s, 0.005);
  // Each position sample is stamped (time_boot_ms → our clock) within 5 ms of when it was
  // read: time_boot_ms truncates to 1 ms, the estimate adds its error.
  ASSERT_GT(samples.positions.size(), 100u);
  EXPECT_GT(samples.attitudes, 100);
  EXPECT_GT(link.stats().pose_samples_unsynced, 0u);  // the first ones, before the first answers
  double worst = 0.0;
  for (const auto& s : samples.positions)
    worst = std::max(worst, std::fabs(toSeconds(s.t) - 100.0 - s.p.x()));
  EXPECT_LT(worst, 0.005);
}

INSTANTIATE_TEST_SUITE_P(PlusMinusTen, TimesyncSil, ::testing::Values(10.0, -10.0));

}  // namespace
}  // namespace snbv
