#include "snbv/planning/nbv_planner.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

#include "support/map_builder.hpp"

using namespace snbv::planning;
using namespace snbv::testing;

namespace {

snbv::PlanningConfig roomConfig() {
  snbv::PlanningConfig c;
  c.bounds.min_m = {-4.0, -4.0, 0.3};
  c.bounds.max_m = {4.0, 4.0, 2.0};
  c.rrt.max_nodes = 150;
  c.gain.ray_columns = 32;
  c.gain.ray_rows = 20;
  return c;
}

// A room: observed free space in x, y ∈ [−2, 2] m, everything else unknown.
std::unique_ptr<snbv::mapping::SemanticTsdfMap> knownCore() {
  auto map = snbv::testing::makeMap(0.1, 8192);
  fillBox(*map, {-20, -20, 0}, {19, 19, 22}, Fill::kFree);
  return map;
}

// A closed, fully observed room of ±half_voxels (walls, floor, ceiling: background), a
// fully refined person (high weight) at x = 1.5 m between two chairs: only its
// surroundings still gain. With `open_wall` the wall at +x is missing (unknown beyond).
std::unique_ptr<snbv::mapping::SemanticTsdfMap> acquiredTargetRoom(int half_voxels, bool open_wall) {
  const int h = half_voxels;
  auto map = snbv::testing::makeMap(0.1, 16384);
  fillBox(*map, {-h, -h, -1}, {h - 1, h - 1, 23}, Fill::kOccupied);
  fillBox(*map, {-h + 1, -h + 1, 0}, {h - 2, h - 2, 22}, Fill::kFree);
  if (open_wall) {
    for (int z = 0; z <= 22; ++z)
      for (int y = -h + 1; y <= h - 2; ++y)
        snbv::testing::setVoxel(*map, {h - 1, y, z}, Fill::kFree, snbv::kBackgroundClass, 0.0f);
  }
  for (int z = 0; z <= 17; ++z)
    for (int y = -2; y <= 2; ++y)
      for (int x = 15; x <= 16; ++x)
        snbv::testing::setVoxel(*map, {x, y, z}, Fill::kOccupied, kPerson, 1000.0f);
  fillBox(*map, {10, -15, 0}, {25, -3, 10}, Fill::kOccupied, kChair);
  fillBox(*map, {10, 3, 0}, {25, 15, 10}, Fill::kOccupied, kChair);
  return map;
}

}  // namespace

TEST(NbvPlanner, SearchesTowardsTheUnknown) {
  auto map = knownCore();
  snbv::ManualClock clock;
  const snbv::ClassId targets[] = {kPerson};
  auto planner = NbvPlanner::create(roomConfig(), snbv::CameraConfig{}, 0.1, targets, clock);
  ASSERT_TRUE(planner);
  const Viewpoint start{{0.0, 0.0, 1.0}, 0.0};
  const PlanResult& r = (*planner)->plan(*map, start, snbv::Deadline::never());
  ASSERT_TRUE(r.status.isOk()) << r.status.message();
  EXPECT_EQ(r.mode, Mode::kSearch);
  EXPECT_TRUE(r.search_mode);
  EXPECT_GE(r.evaluated_nodes, 100u);
  EXPECT_GT(r.best_gain, 0.0);
  EXPECT_FALSE(r.trajectory.empty());
  EXPECT_GT(r.trajectory.duration_s(), 0.0);
  // The goal is a node of the tree inside the known free core (the tree stays in it).
  EXPECT_LE(r.goal.p_W.cwiseAbs().maxCoeff(), 2.0);
  // Every sample of the trajectory is within the speed limit.
  for (double tt = 0.0; tt <= r.trajectory.duration_s(); tt += 0.01) {
    EXPECT_LE(r.trajectory.sample(tt).v_W.norm(), 0.8 + 1e-9);
  }
}

TEST(NbvPlanner, FliesTheBestBranchUpToTheExecutionHorizon) {
  // rrt.execute_m = 0 flies b_1 only (one edge, at most the rewiring radius); a horizon of 3 m flies
  // b_1, b_2, .. of the same best branch (same seed, same map, same tree) until 3 m of path
  // or the branch's end, through every node on the way.
  const Viewpoint start{{0.0, 0.0, 1.0}, 0.0};
  const snbv::ClassId targets[] = {kPerson};
  snbv::ManualClock clock;
  snbv::PlanningConfig c = roomConfig();
  c.rrt.execute_m = 0.0;
  c.rrt.straighten_m = 0.0;  // node by node (straightening: below)
  auto map = knownCore();
  auto one = NbvPlanner::create(c, snbv::CameraConfig{}, 0.1, targets, clock);
  ASSERT_TRUE(one);
  const PlanResult& r1 = (*one)->plan(*map, start, snbv::Deadline::never());
  ASSERT_TRUE(r1.status.isOk()) << r1.status.message();
  EXPECT_EQ(r1.trajectory.viewpointCount(), 2u);
  EXPECT_LE(r1.trajectory.length_m(),
            std::max(c.rrt.max_edge_m, c.rrt.rewire_radius_m) + 1e-9);  // RRT* parents
  const Eigen::Vector3d b1 = r1.goal.p_W;

  c.rrt.execute_m = 3.0;
  auto far = NbvPlanner::create(c, snbv::CameraConfig{}, 0.1, targets, clock);
  ASSERT_TRUE(far);
  const PlanResult& r3 = (*far)->plan(*map, start, snbv::Deadline::never());
  ASSERT_TRUE(r3.status.isOk()) << r3.status.message();
  ASSERT_GE(r3.trajectory.viewpointCount(), 2u);
  EXPECT_EQ(r3.trajectory.viewpoint(1).p_W, b1);  // the same branch, starting with b_1
  EXPECT_EQ(r3.trajectory.viewpoint(r3.trajectory.viewpointCount() - 1).p_W, r3.goal.p_W);
  // Every node but the last was reached before 3 m of path.
  double before_last_m = 0.0;
  for (std::size_t i = 1; i + 1 < r3.trajectory.viewpointCount(); ++i) {
    before_last_m += (r3.trajectory.viewpoint(i).p_W - r3.trajectory.viewpoint(i - 1).p_W).norm();
  }
  EXPECT_LT(before_last_m, 3.0);
  EXPECT_LE(r3.goal.p_W.cwiseAbs().maxCoeff(), 2.0);  // still inside the known free core

  // A search horizon (execute_search_m) applies to search plans only: with execute_m 0
  // and execute_search_m 3 this search plan flies like the 3 m horizon above.
  c.rrt.execute_m = 0.0;
  c.rrt.execute_search_m = 3.0;
  auto search = NbvPlanner::create(c, snbv::CameraConfig{}, 0.1, targets, clock);
  ASSERT_TRUE(search);
  const PlanResult& rs = (*search)->plan(*map, start, snbv::Deadline::never());
  ASSERT_TRUE(rs.status.isOk()) << rs.status.message();
  EXPECT_TRUE(rs.search_mode);
  EXPECT_EQ(rs.trajectory.viewpointCount(), r3.trajectory.viewpointCount());
  EXPECT_EQ(rs.goal.p_W, r3.goal.p_W);

  // Straightened (rrt.straighten_m): the same branch and goal, through no more nodes, each
  // dropped node within the tolerance of the segment that replaced it, and no longer.
  c.rrt.straighten_m = 0.3;
  auto straight = NbvPlanner::create(c, snbv::CameraConfig{}, 0.1, targets, clock);
  ASSERT_TRUE(straight);
  const PlanResult& rt = (*straight)->plan(*map, start, snbv::Deadline::never());
  ASSERT_TRUE(rt.status.isOk()) << rt.status.message();
  EXPECT_EQ(rt.goal.p_W, rs.goal.p_W);
  EXPECT_LE(rt.trajectory.viewpointCount(), rs.trajectory.viewpointCount());
  EXPECT_LE(rt.trajectory.length_m(), rs.trajectory.length_m() + 1e-9);
  EXPECT_LE(rt.trajectory.duration_s(), rs.trajectory.duration_s() + 1e-9);
  std::printf("search leg: %zu viewpoints, %.2f m, %.1f s node by node; %zu, %.2f m, %.1f s straightened\n",
              rs.trajectory.viewpointCount(), rs.trajectory.length_m(), rs.trajectory.duration_s(),
              rt.trajectory.viewpointCount(), rt.trajectory.length_m(), rt.trajectory.duration_s());
  c.rrt.straighten_m = 0.0;

  // RH-NBV flies its first edge whatever the horizon (Bircher et al. 2016).
  c.kind = snbv::PlannerKind::kRhNbv;
  auto rh = NbvPlanner::create(c, snbv::CameraConfig{}, 0.1, targets, clock);
  ASSERT_TRUE(rh);
  const PlanResult& rr = (*rh)->plan(*map, start, snbv::Deadline::never());
  ASSERT_TRUE(rr.status.isOk()) << rr.status.message();
  EXPECT_EQ(rr.trajectory.viewpointCount(), 2u);
}

TEST(NbvPlanner, PlansBackIntoTheFlightVolumeFromJustOutsideIt) {
  // The vehicle sagged 3 cm below the volume's floor (z_min = 0.5 m): the plan starts from
  // the nearest point inside and flies on, instead of holding outside where nothing is
  // reachable; a hold would be inside too.
  auto map = knownCore();
  snbv::ManualClock clock;
  const snbv::ClassId targets[] = {kPerson};
  snbv::PlanningConfig c = roomConfig();
  c.bounds.min_m[2] = 0.5;
  auto planner = NbvPlanner::create(c, snbv::CameraConfig{}, 0.1, targets, clock);
  ASSERT_TRUE(planner);
  const Viewpoint sagged{{0.0, 0.0, 0.47}, 0.0};
  const PlanResult& r = (*planner)->plan(*map, sagged, snbv::Deadline::never());
  ASSERT_TRUE(r.status.isOk()) << r.status.message();
  ASSERT_GT(r.trajectory.duration_s(), 0.0);
  EXPECT_NEAR(r.trajectory.sample(0.0).p_W.z(), 0.47, 1e-9);  // starts where the vehicle is
  EXPECT_GE(r.goal.p_W.z(), 0.5);
}

TEST(NbvPlanner, StartsFromANearbySafePointWhenTooCloseToAWall) {
  // The vehicle hovers 0.3 m from a wall, inside the 0.35 m clearance: the plan starts
  // from the nearest safe point (moving away from the wall) rather than holding there.
  auto map = knownCore();
  fillBox(*map, {3, -20, 0}, {3, 19, 22}, Fill::kOccupied, kChair);
  snbv::ManualClock clock;
  const snbv::ClassId targets[] = {kPerson};
  auto planner = NbvPlanner::create(roomConfig(), snbv::CameraConfig{}, 0.1, targets, clock);
  ASSERT_TRUE(planner);
  const Viewpoint close{{0.05, 0.05, 1.0}, 0.0};
  const PlanResult& r = (*planner)->plan(*map, close, snbv::Deadline::never());
  ASSERT_TRUE(r.status.isOk()) << r.status.message();
  EXPECT_EQ((*planner)->stats().escapes, 1u);
  ASSERT_GT(r.trajectory.duration_s(), 0.0);
  EXPECT_NEAR(r.trajectory.sample(0.0).p_W.x(), 0.05, 1e-9);
  // It never flies closer to the wall (x = 0.3 m) than it started.
  for (double tt = 0.0; tt <= r.trajectory.duration_s(); tt += 0.05)
    EXPECT_LE(r.trajectory.sample(tt).p_W.x(), 0.05 + 0.051);
}

TEST(NbvPlanner, FindsTheTargetThenAcquires) {
  auto map = knownCore();
  // A person standing at x = 1.5 m with chairs next to it.
  fillBox(*map, {15, -2, 0}, {16, 2, 17}, Fill::kOccupied, kPerson);
  fillBox(*map, {15, 4, 0}, {17, 7, 4}, Fill::kOccupied, kChair);
  snbv::ManualClock clock;
  const snbv::ClassId targets[] = {kPerson};
  auto planner = NbvPlanner::create(roomConfig(), snbv::CameraConfig{}, 0.1, targets, clock);
  ASSERT_TRUE(planner);
  const PlanResult& r = (*planner)->plan(*map, {{0.0, 0.0, 1.0}, 0.0}, snbv::Deadline::never());
  EXPECT_EQ(r.event, StrategyEvent::kTargetFound);
  EXPECT_EQ(r.mode, Mode::kAcquisition);
  EXPECT_FALSE(r.search_mode);
  EXPECT_EQ(r.target_voxels, 2u * 5u * 18u);
  EXPECT_GT(r.best_terms.total(), 0.0);
  EXPECT_EQ((*planner)->targetVoxels().size(), r.target_voxels);
}

TEST(NbvPlanner, AcquisitionTerminatesWhenSurroundingsDominate) {
  auto map = acquiredTargetRoom(60, false);
  snbv::ManualClock clock;
  auto cfg = roomConfig();
  cfg.termination.rho = 2.0;
  cfg.termination.c_thre = 2;
  const snbv::ClassId targets[] = {kPerson};
  auto planner = NbvPlanner::create(cfg, snbv::CameraConfig{}, 0.1, targets, clock);
  ASSERT_TRUE(planner);
  StrategyEvent last = StrategyEvent::kNone;
  for (int i = 0; i < 6 && last != StrategyEvent::kMissionDone; ++i) {
    last = (*planner)->plan(*map, {{0.0, 0.0, 1.0}, 0.0}, snbv::Deadline::never()).event;
  }
  EXPECT_EQ(last, StrategyEvent::kMissionDone);
  EXPECT_EQ((*planner)->last().mode, Mode::kDone);
  EXPECT_TRUE((*planner)->last().trajectory.duration_s() == 0.0);  // holds
}

TEST(NbvPlanner, UnknownBeyondTheWallsDoesNotKeepAcquisitionGoing) {
  // The room of the test above, 1 m smaller, its wall behind the target missing (x = 4.9 m,
  // 0.4 m beyond the flight volume grown by 0.5 m): rays from the views
  // run on into unknown space outside the flight volume, where no view will ever go.
  // Counted in S_unknown (s_unknown_margin_m < 0 and count_margin_m < 0) it keeps the
  // target "rich" and acquisition never ends; counted only inside the flight volume
  // grown by 0.5 m, the surroundings dominate as in the closed room.
  const auto run = [](double s_unknown_margin_m) {
    auto map = acquiredTargetRoom(50, true);
    snbv::ManualClock clock;
    auto cfg = roomConfig();
    cfg.termination.rho = 2.0;
    cfg.termination.c_thre = 2;
    cfg.gain.count_margin_m = -1.0;
    cfg.gain.s_unknown_margin_m = s_unknown_margin_m;
    const snbv::ClassId targets[] = {kPerson};
    auto planner = NbvPlanner::create(cfg, snbv::CameraConfig{}, 0.1, targets, clock);
    EXPECT_TRUE(planner);
    StrategyEvent last = StrategyEvent::kNone;
    SemanticTerms first_terms;
    for (int i = 0; i < 6 && last != StrategyEvent::kMissionDone; ++i) {
      last = (*planner)->plan(*map, {{0.0, 0.0, 1.0}, 0.0}, snbv::Deadline::never()).event;
      if (i == 1) first_terms = (*planner)->last().best_terms;
    }
    return std::make_pair(last, first_terms);
  };
  const auto [everywhere, terms_everywhere] = run(-1.0);
  const auto [inside, terms_inside] = run(0.5);
  EXPECT_NE(everywhere, StrategyEvent::kMissionDone);
  EXPECT_EQ(inside, StrategyEvent::kMissionDone);
  EXPECT_GT(terms_everywhere.unknown, terms_inside.unknown);
}

TEST(NbvPlanner, DeadlineGivesBestSoFarAndCountsTheOverrun) {
  auto map = knownCore();
  snbv::ManualClock clock;
  const snbv::ClassId targets[] = {kPerson};
  auto planner = NbvPlanner::create(roomConfig(), snbv::CameraConfig{}, 0.1, targets, clock);
  ASSERT_TRUE(planner);
  const PlanResult& r = (*planner)->plan(*map, {{0.0, 0.0, 1.0}, 0.0}, snbv::Deadline(clock, clock.now()));
  EXPECT_TRUE(r.overrun);
  EXPECT_EQ((*planner)->stats().overruns, 1u);
  EXPECT_EQ(r.evaluated_nodes, 0u);
  EXPECT_EQ(r.goal.p_W, Eigen::Vector3d(0.0, 0.0, 1.0));  // nothing better known: hold
}

TEST(NbvPlanner, NothingObservedYetTurnsInPlace) {
  auto map = snbv::testing::makeMap(0.1, 1024);  // all unknown: only the body's own space is free
  snbv::ManualClock clock;
  const snbv::ClassId targets[] = {kPerson};
  auto planner = NbvPlanner::create(roomConfig(), snbv::CameraConfig{}, 0.1, targets, clock);
  ASSERT_TRUE(planner);
  const PlanResult& r = (*planner)->plan(*map, {{0.0, 0.0, 1.0}, 0.0}, snbv::Deadline::never());
  ASSERT_TRUE(r.status.isOk()) << r.status.message();
  EXPECT_LT((r.goal.p_W - Eigen::Vector3d(0.0, 0.0, 1.0)).norm(), 0.5);
  EXPECT_GT(r.trajectory.duration_s(), 0.0);
}

TEST(NbvPlanner, HoldsWhenBoxedIn) {
  auto map = snbv::testing::makeMap(0.1, 1024);
  fillBox(*map, {-3, -3, 7}, {2, 2, 12}, Fill::kOccupied);  // the vehicle is inside rubble
  snbv::ManualClock clock;
  const snbv::ClassId targets[] = {kPerson};
  auto planner = NbvPlanner::create(roomConfig(), snbv::CameraConfig{}, 0.1, targets, clock);
  ASSERT_TRUE(planner);
  const PlanResult& r = (*planner)->plan(*map, {{0.0, 0.0, 1.0}, 0.0}, snbv::Deadline::never());
  EXPECT_EQ(r.status.code(), snbv::StatusCode::kUnavailable);
  EXPECT_EQ(r.trajectory.duration_s(), 0.0);
  EXPECT_EQ((*planner)->stats().holds, 1u);
}

namespace {

std::unique_ptr<snbv::mapping::SemanticTsdfMap> closedObservedRoom() {
  auto map = snbv::testing::makeMap(0.1, 16384);
  fillBox(*map, {-60, -60, -1}, {59, 59, 23}, Fill::kOccupied);
  fillBox(*map, {-59, -59, 0}, {58, 58, 22}, Fill::kFree);
  return map;
}

std::unique_ptr<NbvPlanner> baseline(snbv::PlannerKind kind, snbv::ManualClock& clock) {
  auto cfg = roomConfig();
  cfg.kind = kind;
  const snbv::ClassId targets[] = {kPerson};
  auto p = NbvPlanner::create(cfg, snbv::CameraConfig{}, 0.1, targets, clock);
  return p ? std::move(p).value() : nullptr;
}

}  // namespace

TEST(RhNbvBaseline, ExploresTheUnknownAndStopsWhenNothingIsLeft) {
  snbv::ManualClock clock;
  auto planner = baseline(snbv::PlannerKind::kRhNbv, clock);
  ASSERT_NE(planner, nullptr);
  auto map = knownCore();
  const PlanResult& r = planner->plan(*map, {{0.0, 0.0, 1.0}, 0.0}, snbv::Deadline::never());
  ASSERT_TRUE(r.status.isOk()) << r.status.message();
  EXPECT_EQ(r.mode, Mode::kSearch);
  EXPECT_GT(r.best_gain, 0.0);
  EXPECT_GE(r.evaluated_nodes, 100u);
  auto room = closedObservedRoom();
  auto fresh = baseline(snbv::PlannerKind::kRhNbv, clock);
  EXPECT_EQ(fresh->plan(*room, {{0.0, 0.0, 1.0}, 0.0}, snbv::Deadline::never()).mode, Mode::kDone);
}

TEST(RhNbvBaseline, IgnoresTheTarget) {
  snbv::ManualClock clock;
  auto planner = baseline(snbv::PlannerKind::kRhNbv, clock);
  ASSERT_NE(planner, nullptr);
  auto map = knownCore();
  fillBox(*map, {15, -2, 0}, {16, 2, 17}, Fill::kOccupied, kPerson);
  const PlanResult& r = planner->plan(*map, {{0.0, 0.0, 1.0}, 0.0}, snbv::Deadline::never());
  EXPECT_GT(r.target_voxels, 0u);  // tracked for the record
  EXPECT_TRUE(r.search_mode);      // but it never switches to acquisition
  EXPECT_EQ(r.event, StrategyEvent::kNone);
}

TEST(FrontierBaseline, FliesTowardsTheNearestFrontierAndLooksAtIt) {
  snbv::ManualClock clock;
  auto planner = baseline(snbv::PlannerKind::kFrontier, clock);
  ASSERT_NE(planner, nullptr);
  auto map = knownCore();
  const PlanResult& r = planner->plan(*map, {{0.0, 0.0, 1.0}, 0.0}, snbv::Deadline::never());
  ASSERT_TRUE(r.status.isOk()) << r.status.message();
  EXPECT_GT(r.frontier_clusters, 0u);
  EXPECT_EQ(r.evaluated_nodes, 0u);  // no view scoring
  EXPECT_EQ(r.mode, Mode::kSearch);
  EXPECT_FALSE(r.trajectory.empty());
  auto room = closedObservedRoom();
  auto fresh = baseline(snbv::PlannerKind::kFrontier, clock);
  const PlanResult& done = fresh->plan(*room, {{0.0, 0.0, 1.0}, 0.0}, snbv::Deadline::never());
  EXPECT_EQ(done.frontier_clusters, 0u);
  EXPECT_EQ(done.mode, Mode::kDone);
}

TEST(FrontierBaseline, ClustersAreCompactAndAClusterThatCannotBeClearedIsSetAside) {
  snbv::ManualClock clock;
  auto planner = baseline(snbv::PlannerKind::kFrontier, clock);
  ASSERT_NE(planner, nullptr);
  auto map = knownCore();  // the frontier is the whole wall of the free core, x, y = ±2 m
  // Split into compact clusters on the walls (one cluster's centroid would be the middle).
  const Viewpoint middle{{0.0, 0.0, 1.0}, 0.0};
  const PlanResult& first = planner->plan(*map, middle, snbv::Deadline::never());
  ASSERT_TRUE(first.status.isOk()) << first.status.message();
  EXPECT_GT(first.frontier_clusters, 4u);
  const Viewpoint goal = first.goal;
  // The map never changes here: planning again from where the first plan led, the same
  // cluster is set aside instead of being looked at forever, and another one is chosen.
  const PlanResult& second = planner->plan(*map, goal, snbv::Deadline::never());
  ASSERT_TRUE(second.status.isOk()) << second.status.message();
  const PlanResult& third = planner->plan(*map, second.goal, snbv::Deadline::never());
  ASSERT_TRUE(third.status.isOk()) << third.status.message();
  EXPECT_GE(planner->stats().frontiers_set_aside, 1u);
  EXPECT_EQ(third.mode, Mode::kSearch);  // other clusters remain
}
