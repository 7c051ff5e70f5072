#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "snbv/sim_hil/vehicle_dynamics.hpp"
#include "snbv/testing/allocation_counter.hpp"

namespace {

using snbv::sim::DynamicsConfig;
using snbv::sim::VehicleDynamics;

constexpr double kPi = 3.14159265358979323846;

double yawOf(const Eigen::Quaterniond& q) {
  const Eigen::Vector3d x = q * Eigen::Vector3d::UnitX();
  return std::atan2(x.y(), x.x());
}

double wrap(double a) {
  return std::atan2(std::sin(a), std::cos(a));
}

std::string report(const VehicleDynamics& d) {
  const auto& l = d.limits();
  return "max v " + std::to_string(l.max_speed_mps) + " m/s, a " + std::to_string(l.max_acceleration_mps2) +
         " m/s2, yaw rate " + std::to_string(l.max_yaw_rate_radps) + " rad/s";
}

}  // namespace

TEST(VehicleDynamics, HoversInPlace) {
  VehicleDynamics d(DynamicsConfig{}, {1, 2, 1.5}, 0.3);
  d.advanceTo(snbv::TimePoint{} + snbv::fromSeconds(10.0));
  EXPECT_LT((d.state().p_W_B - Eigen::Vector3d(1, 2, 1.5)).norm(), 1e-3);
  EXPECT_NEAR(yawOf(d.state().q_W_B), 0.3, 1e-3);
  EXPECT_FALSE(d.limits().exceeded());
}

// Step of 2 m along x and 0.5 m up: within 2 cm after 5 s, overshoot under 1 cm, flown at the
// Table 1 limits without exceeding them (to the 5 % reporting tolerance).
TEST(VehicleDynamics, TracksAStepWithinLimits) {
  VehicleDynamics d(DynamicsConfig{}, {0, 0, 1}, 0.0);
  snbv::Setpoint sp;
  sp.p_W = {2.0, 0.0, 1.5};
  d.setSetpoint(sp);
  double max_x = 0.0;
  double last_outside_s = 0.0;
  for (int i = 1; i <= 800; ++i) {
    d.advanceTo(snbv::TimePoint{} + snbv::fromSeconds(0.01 * i));
    max_x = std::max(max_x, d.state().p_W_B.x());
    if ((d.state().p_W_B - sp.p_W).norm() > 0.02) last_outside_s = 0.01 * i;
  }
  EXPECT_LT(last_outside_s, 5.0);
  EXPECT_LT((d.state().p_W_B - sp.p_W).norm(), 0.005);
  EXPECT_LT(max_x - 2.0, 0.01);
  EXPECT_FALSE(d.limits().exceeded()) << report(d);
  EXPECT_GT(d.limits().max_speed_mps, 0.7);  // it did fly at about the limit
}

TEST(VehicleDynamics, YawStepIsRateLimited) {
  VehicleDynamics d(DynamicsConfig{}, {0, 0, 1}, 0.0);
  snbv::Setpoint sp;
  sp.p_W = {0, 0, 1};
  sp.yaw_rad = kPi / 2;
  d.setSetpoint(sp);
  d.advanceTo(snbv::TimePoint{} + snbv::fromSeconds(1.0));
  // At most π/4 rad/s: no more than ~45° after one second.
  EXPECT_LT(yawOf(d.state().q_W_B), kPi / 4 + 0.02);
  d.advanceTo(snbv::TimePoint{} + snbv::fromSeconds(5.0));
  EXPECT_NEAR(yawOf(d.state().q_W_B), kPi / 2, 0.01);
  EXPECT_FALSE(d.limits().exceeded()) << report(d);
}

// A circle of radius 1.5 m at 0.5 m/s with the heading along the path: after one lap of
// settling, position error < 3 cm and heading error < 0.05 rad, within limits.
TEST(VehicleDynamics, TracksACircle) {
  const double r = 1.5, speed = 0.5, w = speed / r;
  VehicleDynamics d(DynamicsConfig{}, {r, 0, 1.2}, kPi / 2);
  double max_err = 0.0, max_yaw_err = 0.0;
  const double lap = 2 * kPi / w;
  for (int i = 0; i <= static_cast<int>(2 * lap * 50); ++i) {
    const double t = i / 50.0;  // a 50 Hz setpoint stream
    snbv::Setpoint sp;
    sp.p_W = {r * std::cos(w * t), r * std::sin(w * t), 1.2};
    sp.v_W = {-speed * std::sin(w * t), speed * std::cos(w * t), 0.0};
    sp.yaw_rad = wrap(w * t + kPi / 2);
    sp.yaw_rate_radps = w;
    d.setSetpoint(sp);
    d.advanceTo(snbv::TimePoint{} + snbv::fromSeconds(t + 0.02));
    if (t > lap) {
      const double tt = toSeconds(d.state().stamp);
      const Eigen::Vector3d ref(r * std::cos(w * tt), r * std::sin(w * tt), 1.2);
      max_err = std::max(max_err, (d.state().p_W_B - ref).norm());
      max_yaw_err = std::max(max_yaw_err, std::abs(wrap(yawOf(d.state().q_W_B) - (w * tt + kPi / 2))));
    }
  }
  EXPECT_LT(max_err, 0.03);
  EXPECT_LT(max_yaw_err, 0.05);
  EXPECT_FALSE(d.limits().exceeded()) << report(d);
}

// Setpoints that jump (a replan from another state, a hold after a failure, a reversal at
// full speed) saturate the acceleration command; the flown acceleration must still stay
// within the autopilot's limit (5 % tolerance). The simulated controller clamps its
// acceleration command at the limit but does not shape it with a jerk limit as ArduPilot's
// AC_PosControl does (PSC_JERK_XY / PSC_JERK_Z, default 5 m/s^3), so its transients are
// harsher than a real Copter's, never kinder. This passed before the trajectory changes
// too: the missions' excess came from tracking planned ramps (Tracking.*), not from jumps.
TEST(VehicleDynamics, JumpingSetpointsStayWithinTheAccelerationLimit) {
  VehicleDynamics d(DynamicsConfig{}, {0, 0, 1.2}, 0.0);
  double t = 0.0;
  const auto fly = [&](const snbv::Setpoint& sp, double seconds) {
    for (const double end = t + seconds; t < end - 1e-9;) {
      t += 0.02;
      d.setSetpoint(sp);
      d.advanceTo(snbv::TimePoint{} + snbv::fromSeconds(t));
    }
  };
  snbv::Setpoint sp;
  for (int i = 0; i < 3; ++i) {
    // Cruise along +x at the speed limit, then a setpoint 2 m behind moving the other way.
    sp.p_W = {d.state().p_W_B.x() + 6.0, 0.0, 1.2};
    sp.v_W = {0.8, 0.0, 0.0};
    fly(sp, 3.0);
    sp.p_W = {d.state().p_W_B.x() - 2.0, 0.5, 0.8};
    sp.v_W = {-0.8, 0.3, -0.2};
    fly(sp, 1.5);
    sp.p_W = d.state().p_W_B + Eigen::Vector3d(0.0, -1.0, 0.6);  // and a hold elsewhere
    sp.v_W = Eigen::Vector3d::Zero();
    fly(sp, 3.0);
  }
  EXPECT_FALSE(d.limits().exceeded()) << report(d);
  EXPECT_GT(d.limits().max_acceleration_mps2, 0.7);  // the command did saturate
}

TEST(VehicleDynamics, ReportsExceededLimitsAndTiltsTheCamera) {
  DynamicsConfig c;
  c.autopilot.max_velocity_mps = 2.0;  // an autopilot allowed to go faster than the onboard limits
  c.autopilot.max_acceleration_mps2 = 3.0;
  VehicleDynamics d(c, {0, 0, 1}, 0.0);
  const Eigen::Isometry3d level = d.T_W_C();
  snbv::Setpoint sp;
  sp.p_W = {5, 0, 1};
  d.setSetpoint(sp);
  d.advanceTo(snbv::TimePoint{} + snbv::fromSeconds(0.5));
  // Accelerating forward: nose down, so the camera looks down compared with hovering.
  const Eigen::Vector3d axis_level = level.linear().col(2), axis_now = d.T_W_C().linear().col(2);
  EXPECT_GT(axis_level.z() - axis_now.z(), 0.1);
  const double pitch = std::atan2(d.acceleration_W().x(), 9.80665);
  EXPECT_NEAR(std::asin(-axis_now.z()), pitch, 0.05);
  d.advanceTo(snbv::TimePoint{} + snbv::fromSeconds(4.0));
  EXPECT_TRUE(d.limits().exceeded());
  EXPECT_GT(d.limits().speed_exceeded_steps, 0u);
  EXPECT_GT(d.limits().acceleration_exceeded_steps, 0u);
  EXPECT_LT(d.limits().first_exceeded, snbv::TimePoint{} + snbv::fromSeconds(0.5));
}

TEST(VehicleDynamics, RejectsNonFiniteSetpointsAndDoesNotAllocate) {
  VehicleDynamics d(DynamicsConfig{}, {0, 0, 1}, 0.0);
  snbv::Setpoint bad;
  bad.p_W = {std::nan(""), 0, 1};
  snbv::testing::AllocationCounter heap;
  d.setSetpoint(bad);
  d.advanceTo(snbv::TimePoint{} + snbv::fromSeconds(1.0));
  const auto allocations = heap.count();
  EXPECT_EQ(allocations, 0u);
  EXPECT_EQ(d.rejectedSetpoints(), 1u);
  EXPECT_LT((d.state().p_W_B - Eigen::Vector3d(0, 0, 1)).norm(), 1e-3);
  EXPECT_EQ(d.stepDuration(), std::chrono::milliseconds(2));  // 500 Hz
}
