#include "snbv/planning/trajectory.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "snbv/testing/allocation_counter.hpp"

using namespace snbv::planning;

namespace {

snbv::LimitsConfig paperLimits() {
  return {};
}  // 0.8 m/s, 0.8 m/s², π/4 rad/s

const SafetyCheck kEverywhereSafe = [](const Eigen::Vector3d&) { return true; };

}  // namespace

TEST(WrapAngle, IntoMinusPiPi) {
  EXPECT_NEAR(wrapAngle(3.0 * std::numbers::pi), std::numbers::pi, 1e-12);
  EXPECT_NEAR(wrapAngle(-3.0 * std::numbers::pi / 2.0), std::numbers::pi / 2.0, 1e-12);
  EXPECT_NEAR(wrapAngle(0.1), 0.1, 1e-15);
}

TEST(Trajectory, RampCruiseRampDurationKnownAnswer) {
  Trajectory traj;
  const Viewpoint vps[] = {{{0, 0, 1}, 0.0}, {{4, 0, 1}, 0.0}};
  ASSERT_TRUE(traj.build(vps, paperLimits(), kEverywhereSafe, 0.05).isOk());
  // 4 m at 0.8 m/s with a peak of 0.8 m/s²: each half-cosine ramp lasts π/2·v/a = π/2 s and
  // covers v·π/4 = 0.2π m; the cruise covers 4 − 0.4π m in 5 − π/2 s → 5 + π/2 s.
  const double ramp_s = std::numbers::pi / 2.0;
  EXPECT_NEAR(traj.duration_s(), 5.0 + ramp_s, 1e-9);
  EXPECT_NEAR(traj.length_m(), 4.0, 1e-12);
  const auto mid = traj.sample(0.5 * traj.duration_s());
  EXPECT_NEAR(mid.p_W.x(), 2.0, 1e-9);
  EXPECT_NEAR(mid.v_W.x(), 0.8, 1e-9);
  EXPECT_NEAR(mid.a_W.norm(), 0.0, 1e-12);
  // Half-way up the ramp: half the speed, the full acceleration; at its start, none.
  EXPECT_NEAR(traj.sample(0.5 * ramp_s).v_W.x(), 0.4, 1e-9);
  EXPECT_NEAR(traj.sample(0.5 * ramp_s).a_W.x(), 0.8, 1e-9);
  EXPECT_NEAR(traj.sample(1e-9).a_W.norm(), 0.0, 1e-6);
  EXPECT_NEAR(traj.sample(traj.duration_s() - 0.5 * ramp_s).a_W.x(), -0.8, 1e-9);
  EXPECT_NEAR(minTranslationTime_s(4.0, 0.8, 0.8), traj.duration_s(), 1e-9);
  const auto end = traj.sample(100.0);
  EXPECT_NEAR(end.p_W.x(), 4.0, 1e-9);
  EXPECT_NEAR(end.v_W.norm(), 0.0, 1e-12);
}

TEST(Trajectory, ShortSegmentIsTriangular) {
  Trajectory traj;
  const Viewpoint vps[] = {{{0, 0, 1}, 0.0}, {{0.2, 0, 1}, 0.0}};
  ASSERT_TRUE(traj.build(vps, paperLimits(), kEverywhereSafe, 0.05).isOk());
  // Up and down without cruising: 0.2 = v·t_a with t_a = π/2·v/a → T = 2·sqrt(π/2·0.2/0.8).
  EXPECT_NEAR(traj.duration_s(), 2.0 * std::sqrt(std::numbers::pi / 2.0 * 0.2 / 0.8), 1e-9);
  EXPECT_NEAR(minTranslationTime_s(0.2, 0.8, 0.8), traj.duration_s(), 1e-9);
  EXPECT_NEAR(traj.sample(0.25 * traj.duration_s()).a_W.x(), 0.8, 1e-9);
}

TEST(Trajectory, YawOnlyTurnRespectsYawRate) {
  Trajectory traj;
  const Viewpoint vps[] = {{{1, 1, 1}, 0.0}, {{1, 1, 1}, std::numbers::pi / 2.0}};
  ASSERT_TRUE(traj.build(vps, paperLimits(), kEverywhereSafe, 0.05).isOk());
  EXPECT_NEAR(traj.duration_s(), 2.0, 1e-9);  // π/2 at π/4 rad/s
  EXPECT_NEAR(traj.sample(1.0).yaw_rad, std::numbers::pi / 4.0, 1e-9);
  EXPECT_NEAR(traj.sample(1.0).yaw_rate_radps, std::numbers::pi / 4.0, 1e-9);
}

TEST(Trajectory, TurnsTheShortWayRound) {
  Trajectory traj;
  const Viewpoint vps[] = {{{0, 0, 1}, 3.0}, {{0, 0, 1}, -3.0}};  // 0.28 rad through ±π
  ASSERT_TRUE(traj.build(vps, paperLimits(), kEverywhereSafe, 0.05).isOk());
  EXPECT_LT(traj.duration_s(), 0.4);
}

TEST(Trajectory, RejectsUnsafeSegmentsAndBadInput) {
  Trajectory traj;
  const SafetyCheck wall = [](const Eigen::Vector3d& p) { return p.x() < 1.0 || p.x() > 1.1; };
  const Viewpoint through[] = {{{0, 0, 1}, 0.0}, {{2, 0, 1}, 0.0}};
  EXPECT_EQ(traj.build(through, paperLimits(), wall, 0.05).code(), snbv::StatusCode::kUnavailable);
  EXPECT_TRUE(traj.empty());
  const Viewpoint nan[] = {{{0, 0, NAN}, 0.0}, {{2, 0, 1}, 0.0}};
  EXPECT_EQ(traj.build(nan, paperLimits(), kEverywhereSafe, 0.05).code(), snbv::StatusCode::kInvalidArgument);
  EXPECT_EQ(traj.build({}, paperLimits(), kEverywhereSafe, 0.05).code(), snbv::StatusCode::kInvalidArgument);
}

// Property: over random branches, sampled finely, speed, acceleration and yaw rate stay
// within the limits, the path is continuous and it ends at the last viewpoint; the
// acceleration in the setpoints is the speed's derivative and changes continuously (no
// step for the autopilot: |Δa| ≤ π·a_max/t_a·dt with t_a ≥ the ramp of the slowest segment).
TEST(Trajectory, RandomBranchesNeverExceedLimits) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> pos(-5.0, 5.0);
  std::uniform_real_distribution<double> yaw(-std::numbers::pi, std::numbers::pi);
  std::uniform_int_distribution<int> count(2, 8);
  const auto limits = paperLimits();
  const double dt = 0.002;
  for (int trial = 0; trial < 200; ++trial) {
    std::vector<Viewpoint> vps(static_cast<std::size_t>(count(rng)));
    for (auto& vp : vps) vp = {{pos(rng), pos(rng), 1.0 + 0.2 * pos(rng)}, yaw(rng)};
    Trajectory traj;
    ASSERT_TRUE(traj.build(vps, limits, kEverywhereSafe, 0.05).isOk());
    auto prev = traj.sample(0.0);
    EXPECT_NEAR((prev.p_W - vps.front().p_W).norm(), 0.0, 1e-9);
    for (double t = dt; t <= traj.duration_s(); t += dt) {
      const auto sp = traj.sample(t);
      ASSERT_LE(sp.v_W.norm(), limits.max_velocity_mps + 1e-9) << "trial " << trial << " t " << t;
      ASSERT_LE(std::fabs(sp.yaw_rate_radps), limits.max_yaw_rate_radps + 1e-9);
      const double accel = (sp.v_W - prev.v_W).norm() / dt;
      ASSERT_LE(accel, limits.max_acceleration_mps2 + 1e-6) << "trial " << trial << " t " << t;
      ASSERT_LE(sp.a_W.norm(), limits.max_acceleration_mps2 + 1e-9);
      const bool corner = (sp.v_W.norm() < 1e-3 || prev.v_W.norm() < 1e-3);  // a viewpoint: direction changes
      if (!corner) {
        ASSERT_NEAR(((sp.v_W - prev.v_W) / dt - 0.5 * (sp.a_W + prev.a_W)).norm(), 0.0, 0.01)
            << "trial " << trial << " t " << t;
        ASSERT_LE((sp.a_W - prev.a_W).norm(), 0.1)
            << "trial " << trial << " t " << t;  // 2 ms: a jump, not a ramp
      }
      ASSERT_LE((sp.p_W - prev.p_W).norm(), limits.max_velocity_mps * dt + 1e-9);  // continuous
      ASSERT_LE(std::fabs(wrapAngle(sp.yaw_rad - prev.yaw_rad)), limits.max_yaw_rate_radps * dt + 1e-9);
      prev = sp;
    }
    const auto end = traj.sample(traj.duration_s());
    EXPECT_NEAR((end.p_W - vps.back().p_W).norm(), 0.0, 1e-6);
    EXPECT_NEAR(wrapAngle(end.yaw_rad - vps.back().yaw_rad), 0.0, 1e-6);
  }
}

TEST(Trajectory, SamplingDoesNotAllocate) {
  Trajectory traj;
  const Viewpoint vps[] = {{{0, 0, 1}, 0.0}, {{3, 1, 1.5}, 1.0}, {{1, 2, 1}, -2.0}};
  ASSERT_TRUE(traj.build(vps, paperLimits(), kEverywhereSafe, 0.05).isOk());
  std::vector<snbv::Setpoint> out(2000);
  snbv::testing::AllocationCounter heap;
  const std::size_t n = traj.sampleInto(50.0, out);
  const auto allocations = heap.count();
  EXPECT_GT(n, 100u);
  EXPECT_NEAR(static_cast<double>(n - 1) / 50.0, traj.duration_s(), 0.02 + 1e-9);
  EXPECT_EQ(allocations, 0u);
}

// straighten(): a branch that wanders within the tolerance of a straight line becomes one
// segment, and is flown faster than node by node; a wall (unsafe space) between the ends,
// or a node farther from the line than the tolerance, keeps the nodes that go round it.
TEST(Straighten, JoinsNodesNearAStraightSafeLine) {
  std::vector<Viewpoint> leg = {{{0, 0, 1}, 0.0}, {{1, 0.1, 1}, 0.3}, {{2, -0.1, 1}, 0.1}, {{3, 0, 1}, 0.2}};
  const std::vector<Viewpoint> original = leg;
  Trajectory node_by_node;
  ASSERT_TRUE(node_by_node.build(original, paperLimits(), kEverywhereSafe, 0.05).isOk());

  leg.resize(straighten(leg, 0, 0.2, kEverywhereSafe, 0.05));
  ASSERT_EQ(leg.size(), 2u);
  EXPECT_EQ(leg.front().p_W, original.front().p_W);
  EXPECT_EQ(leg.back().p_W, original.back().p_W);
  EXPECT_DOUBLE_EQ(leg.back().yaw_rad, original.back().yaw_rad);
  Trajectory straight;
  ASSERT_TRUE(straight.build(leg, paperLimits(), kEverywhereSafe, 0.05).isOk());
  // 3 m at 0.8 m/s with π/2·v/a ramps: 5.32 s; node by node three ramps up and down: 7.79 s.
  EXPECT_NEAR(straight.duration_s(), 3.0 / 0.8 + std::numbers::pi / 2.0, 1e-9);
  EXPECT_LT(straight.duration_s(), 0.75 * node_by_node.duration_s());

  // A tolerance below the nodes' 0.1 m offset keeps them all; 0 keeps them all.
  std::vector<Viewpoint> tight = original;
  EXPECT_EQ(straighten(tight, 0, 0.05, kEverywhereSafe, 0.05), 4u);
  EXPECT_EQ(straighten(tight, 0, 0.0, kEverywhereSafe, 0.05), 4u);
}

TEST(Straighten, KeepsTheNodesThatGoRoundUnsafeSpaceAndThoseBeforeFirst) {
  // An L round a block at x in [1, 2], y in [-1, 1]: the diagonal crosses it.
  const SafetyCheck block = [](const Eigen::Vector3d& p) {
    return !(p.x() > 1.0 && p.x() < 2.0 && p.y() > -1.0 && p.y() < 1.0);
  };
  std::vector<Viewpoint> leg = {
      {{0, 0, 1}, 0.0}, {{0.5, 1.5, 1}, 0.0}, {{2.5, 1.5, 1}, 0.0}, {{3, 0, 1}, 0.0}};
  EXPECT_EQ(straighten(leg, 0, 10.0, block, 0.05), 4u);  // every shortcut crosses the block

  // Nodes before `first` (a recovery stretch) stay even where a shortcut would be safe.
  std::vector<Viewpoint> line = {
      {{0, 0, 1}, 0.0}, {{1, 0, 1}, 0.0}, {{2, 0, 1}, 0.0}, {{3, 0, 1}, 0.0}, {{4, 0, 1}, 0.0}};
  ASSERT_EQ(straighten(line, 1, 0.1, kEverywhereSafe, 0.05), 3u);
  EXPECT_EQ(line[0].p_W.x(), 0.0);
  EXPECT_EQ(line[1].p_W.x(), 1.0);
  EXPECT_EQ(line[2].p_W.x(), 4.0);
  // Every straightened segment is itself safe and near the dropped nodes: random branches.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 200; ++trial) {
    std::vector<Viewpoint> branch(8);
    for (std::size_t i = 1; i < branch.size(); ++i) {
      branch[i].p_W = branch[i - 1].p_W + Eigen::Vector3d(0.8 + 0.2 * u(rng), 0.6 * u(rng), 0.1 * u(rng));
    }
    const SafetyCheck pillar = [](const Eigen::Vector3d& p) {
      return (p.head<2>() - Eigen::Vector2d(3.0, 0.5)).norm() > 0.4;
    };
    bool start_safe = true;
    for (std::size_t i = 0; i + 1 < branch.size(); ++i) {
      Trajectory t;
      start_safe = start_safe && t.build(std::span(branch).subspan(i, 2), paperLimits(), pillar, 0.05).isOk();
    }
    if (!start_safe) continue;  // only branches that were safe node by node
    std::vector<Viewpoint> s = branch;
    s.resize(straighten(s, 0, 0.3, pillar, 0.05));
    Trajectory t;
    EXPECT_TRUE(t.build(s, paperLimits(), pillar, 0.05).isOk()) << trial;
    EXPECT_EQ(s.back().p_W, branch.back().p_W);
  }
}
