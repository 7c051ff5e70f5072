// The planner's trajectories flown by the SIL vehicle: the flown state must stay within the
// paper's Table 1 limits (the harness reports a violation above limit × 1.05), which the
// trajectory meets only with the margin it leaves the autopilot (limits.tracking_margin).
#include <gtest/gtest.h>

#include <algorithm>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "snbv/planning/config.hpp"
#include "snbv/planning/trajectory.hpp"
#include "snbv/sim_hil/vehicle_dynamics.hpp"

namespace {

using snbv::planning::Trajectory;
using snbv::planning::Viewpoint;

struct Flown {
  snbv::sim::LimitReport limits;
  double max_error_m = 0.0;
};

// Flies `vps` as the onboard side does: the trajectory within tracking_margin × limits,
// sampled at 50 Hz into position, velocity and acceleration setpoints.
Flown fly(const std::vector<Viewpoint>& vps, bool feed_forward) {
  const snbv::LimitsConfig paper;  // Table 1, and the planner's default margin
  snbv::LimitsConfig traj_limits = paper;
  traj_limits.max_velocity_mps *= paper.tracking_margin;
  traj_limits.max_acceleration_mps2 *= paper.tracking_margin;
  traj_limits.max_yaw_rate_radps *= paper.tracking_margin;
  Trajectory traj;
  EXPECT_TRUE(traj.build(
                      vps, traj_limits, [](const Eigen::Vector3d&) { return true; }, 0.05)
                  .isOk());
  snbv::sim::VehicleDynamics vehicle(snbv::sim::DynamicsConfig{}, vps.front().p_W, vps.front().yaw_rad);
  Flown f;
  for (double t = 0.0; t < traj.duration_s() + 2.0; t += 0.02) {
    snbv::Setpoint sp = traj.sample(t);
    if (!feed_forward) sp.a_W.setZero();
    vehicle.setSetpoint(sp);
    vehicle.advanceTo(snbv::TimePoint{} + snbv::fromSeconds(t + 0.02));
    f.max_error_m = std::max(f.max_error_m, (vehicle.state().p_W_B - traj.sample(t + 0.02).p_W).norm());
  }
  f.limits = vehicle.limits();
  return f;
}

std::string describe(const Flown& f) {
  return "max v " + std::to_string(f.limits.max_speed_mps) + " m/s, a " +
         std::to_string(f.limits.max_acceleration_mps2) + " m/s2, yaw rate " +
         std::to_string(f.limits.max_yaw_rate_radps) + " rad/s, tracking error " +
         std::to_string(f.max_error_m) + " m";
}

}  // namespace

// Random branches of edges up to 1 m (the tree's steering distance) with random yaws: the
// flown acceleration stays under the limit itself (0.8 m/s², the report allows 5 % more; 0.77
// worst here) and the vehicle keeps within 3 cm of the trajectory. With linear ramps and no
// acceleration feed-forward, single straight segments were flown at up to 0.78 m/s² and
// 0.58 m/s (trajectory: 0.48 each) 6 cm behind, and whole missions exceeded 0.84 m/s².
TEST(Tracking, PlannedBranchesAreFlownWithinTheLimits) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> step(-1.0, 1.0), yaw(-std::numbers::pi, std::numbers::pi);
  double worst_a = 0.0, worst_e = 0.0;
  for (int trial = 0; trial < 40; ++trial) {
    std::vector<Viewpoint> vps{{{5.0, 5.0, 1.2}, yaw(rng)}};
    for (int i = 0; i < 5; ++i) {
      Eigen::Vector3d d(step(rng), step(rng), 0.4 * step(rng));
      d *= (0.2 + 0.8 * std::abs(step(rng))) / d.norm();
      vps.push_back({vps.back().p_W + d, yaw(rng)});
    }
    const Flown f = fly(vps, true);
    EXPECT_FALSE(f.limits.exceeded()) << "trial " << trial << ": " << describe(f);
    worst_a = std::max(worst_a, f.limits.max_acceleration_mps2);
    worst_e = std::max(worst_e, f.max_error_m);
  }
  EXPECT_LT(worst_a, 0.8);
  EXPECT_LT(worst_e, 0.03);
}

// The feed-forward is what keeps the vehicle on the trajectory: without it the autopilot's
// velocity loop has to fall behind to make the acceleration, and catches up harder.
TEST(Tracking, TheAccelerationFeedForwardHalvesTheTrackingError) {
  const std::vector<Viewpoint> vps{{{0, 0, 1.2}, 0.0}, {{2.0, 0.0, 1.2}, 0.0}, {{2.0, 1.0, 1.7}, 1.0}};
  const Flown with = fly(vps, true), without = fly(vps, false);
  EXPECT_LT(with.max_error_m, 0.5 * without.max_error_m) << describe(with) << " / " << describe(without);
  EXPECT_LT(with.limits.max_acceleration_mps2, without.limits.max_acceleration_mps2);
}
