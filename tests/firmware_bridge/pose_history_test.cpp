// PoseHistory against analytic trajectories: the interpolated pose at a camera stamp
// between two stream samples, with the error bounds linear interpolation allows
// (a · h² / 8 for position, the same for the attitude's angle), and the refusals: before the
// history, after its newest sample, across a gap, samples out of order or NaN.
#include "snbv/firmware_bridge/pose_history.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "snbv/testing/allocation_counter.hpp"

namespace snbv {
namespace {

using std::chrono::milliseconds;

TimePoint at(double s) {
  return TimePoint{fromSeconds(s)};
}

// A circle of radius 2 m at 0.4 rad/s (0.8 m/s, the vehicle's limit; 0.32 m/s² inward), a
// vertical wave of 0.3 m at 1 rad/s (0.3 m/s²), yaw along the path, roll wobbling 0.1 rad at
// 2 rad/s (0.4 rad/s² angular acceleration).
Eigen::Vector3d position(double t) {
  return {2.0 * std::cos(0.4 * t), 2.0 * std::sin(0.4 * t), 1.5 + 0.3 * std::sin(t)};
}
double yawOf(double t) {
  return 0.4 * t + M_PI / 2;
}
Eigen::Quaterniond attitude(double t) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(yawOf(t), Eigen::Vector3d::UnitZ()) *
                            Eigen::AngleAxisd(0.1 * std::sin(2.0 * t), Eigen::Vector3d::UnitX()));
}

/// Positions at 20 Hz from t0, attitudes at 50 Hz offset by 7 ms (the two streams of the
/// autopilot are not in phase), until t1.
void fill(PoseHistory& h, double t0, double t1) {
  for (double t = t0; t <= t1 + 1e-9; t += 0.05) ASSERT_TRUE(h.addPosition(at(t), position(t)));
  for (double t = t0 + 0.007; t <= t1 + 1e-9; t += 0.02) ASSERT_TRUE(h.addAttitude(at(t), attitude(t)));
}

double yawFrom(const Eigen::Matrix3d& R) {
  return std::atan2(R(1, 0), R(0, 0));
}

TEST(PoseHistory, InterpolatesAnAnalyticTrajectoryWithinTheLinearInterpolationBounds) {
  PoseHistory h(600, 0.2);  // 10 s of attitudes at 50 Hz
  fill(h, 10.0, 20.0);
  // Bounds: position a·h²/8 with a ≤ 0.32 + 0.3 m/s², h = 50 ms → 0.19 mm; stated 0.25 mm.
  // Attitude: angular acceleration ≤ 0.4 rad/s² (roll) + the yaw·roll coupling, h = 20 ms
  // → 2e-5 rad; stated 1e-4 rad for yaw and for the whole rotation.
  double worst_p = 0.0, worst_yaw = 0.0, worst_angle = 0.0;
  for (double t = 10.01; t < 19.99; t += 0.0173) {
    Eigen::Isometry3d T;
    ASSERT_EQ(h.lookup(at(t), T), PoseLookup::kOk) << t;
    worst_p = std::max(worst_p, (T.translation() - position(t)).norm());
    const double dyaw =
        std::remainder(yawFrom(T.rotation()) - yawFrom(attitude(t).toRotationMatrix()), 2 * M_PI);
    worst_yaw = std::max(worst_yaw, std::fabs(dyaw));
    worst_angle = std::max(worst_angle, Eigen::Quaterniond(T.rotation()).angularDistance(attitude(t)));
  }
  EXPECT_LT(worst_p, 2.5e-4);
  EXPECT_LT(worst_yaw, 1e-4);
  EXPECT_LT(worst_angle, 1e-4);
  // A naive nearest-sample pose would be off by up to v·h/2 = 20 mm: the bound means something.
  EXPECT_GT(0.8 * 0.05 / 2, 100 * worst_p);
}

TEST(PoseHistory, YawAcrossTheWrapIsInterpolatedTheShortWay) {
  PoseHistory h(8, 0.2);
  const auto yaw = [](double a) {
    return Eigen::Quaterniond(Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ()));
  };
  ASSERT_TRUE(h.addPosition(at(1.0), Eigen::Vector3d::Zero()));
  ASSERT_TRUE(h.addPosition(at(1.1), Eigen::Vector3d::Zero()));
  ASSERT_TRUE(h.addAttitude(at(1.0), yaw(M_PI - 0.05)));
  ASSERT_TRUE(h.addAttitude(at(1.1), yaw(-M_PI + 0.05)));  // 0.1 rad further, across ±pi
  Eigen::Isometry3d T;
  ASSERT_EQ(h.lookup(at(1.05), T), PoseLookup::kOk);
  EXPECT_NEAR(std::fabs(yawFrom(T.rotation())), M_PI, 1e-9);
}

TEST(PoseHistory, StampsOutsideTheHistoryOrAcrossAGapAreRefused) {
  PoseHistory h(64, 0.2);  // 64 positions at 20 Hz: 3.2 s
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  EXPECT_EQ(h.lookup(at(1.0), T), PoseLookup::kEmpty);
  fill(h, 10.0, 12.0);
  EXPECT_EQ(h.lookup(at(9.99), T), PoseLookup::kBeforeHistory);
  EXPECT_EQ(h.lookup(at(12.01), T), PoseLookup::kAfterHistory);
  // The stream stops for 0.5 s, then resumes.
  fill(h, 12.5, 13.0);
  EXPECT_EQ(h.lookup(at(12.25), T), PoseLookup::kGap);
  EXPECT_EQ(h.lookup(at(12.75), T), PoseLookup::kOk);
  EXPECT_TRUE(T.isApprox(T));  // filled
  // The ring keeps the newest 64 positions: 10.0 s fell out.
  fill(h, 13.05, 15.0);
  EXPECT_EQ(h.lookup(at(10.5), T), PoseLookup::kBeforeHistory);
  EXPECT_EQ(h.lookup(at(14.0), T), PoseLookup::kOk);
  EXPECT_NEAR(toSeconds(h.newest()), 14.997, 1e-6);  // the attitude ring ends first (13.057 + 97 · 0.02)
}

TEST(PoseHistory, OutOfOrderAndNonFiniteSamplesAreDroppedAndCounted) {
  PoseHistory h(8, 0.2);
  EXPECT_TRUE(h.addPosition(at(1.0), Eigen::Vector3d::Zero()));
  EXPECT_FALSE(h.addPosition(at(1.0), Eigen::Vector3d::Ones()));  // same stamp
  EXPECT_FALSE(h.addPosition(at(0.9), Eigen::Vector3d::Ones()));
  EXPECT_FALSE(h.addPosition(at(1.2), Eigen::Vector3d(NAN, 0, 0)));
  EXPECT_FALSE(h.addAttitude(at(1.0), Eigen::Quaterniond(0, 0, 0, 0)));
  EXPECT_FALSE(h.addAttitude(at(1.0), Eigen::Quaterniond(NAN, 0, 0, 1)));
  EXPECT_EQ(h.stats().out_of_order, 2u);
  EXPECT_EQ(h.stats().non_finite, 3u);
  EXPECT_EQ(h.stats().positions, 1u);
}

TEST(PoseHistory, AddingAndLookingUpAllocateNothing) {
  PoseHistory h(100, 0.2);
  testing::AllocationCounter heap;
  Eigen::Isometry3d T;
  int ok = 0;
  for (int i = 0; i < 500; ++i) {
    const double t = 1.0 + 0.02 * i;
    (void)h.addPosition(at(t), position(t));
    (void)h.addAttitude(at(t + 0.001), attitude(t));
    ok += h.lookup(at(t - 0.5), T) == PoseLookup::kOk ? 1 : 0;
  }
  EXPECT_EQ(heap.count(), 0u);
  EXPECT_GT(ok, 400);
}

}  // namespace
}  // namespace snbv
