// The heading choice on the ray panorama (GainEvaluator::chooseHeading) against a
// brute-force search with the exact evaluator at 1° over the same headings, and the
// planner's views in acquisition facing their target.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numbers>
#include <random>
#include <utility>
#include <vector>

#include "snbv/planning/gain_evaluator.hpp"
#include "snbv/planning/nbv_planner.hpp"
#include "snbv/testing/allocation_counter.hpp"
#include "support/map_builder.hpp"

using namespace snbv::planning;
using namespace snbv::testing;

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

PlanningVolume volumeFor(const snbv::mapping::SemanticTsdfMap& map, snbv::ClassId target) {
  snbv::BoundsConfig b;
  b.min_m = {-2.0, -2.0, 0.3};
  b.max_m = {2.0, 2.0, 1.5};
  PlanningVolume v(b, 0.1, 5.0 + 0.2);
  v.rebuild(map, target);
  return v;
}

double score(const NodeGain& g, bool semantic) {
  return semantic ? g.semantic.total() : g.visible;
}

struct BruteForce {
  double yaw_rad = 0.0;  ///< the choice rule on exact gains: the middle of the best's plateau
  double gain = -1.0;    ///< the largest exact gain
};

// The exact gain at every whole degree of the window, and the same rule as the panorama's
// (the middle of the headings within near_best of the largest, around it).
BruteForce bruteForce(GainEvaluator& eval, const GainContext& ctx, const Eigen::Vector3d& p,
                      const HeadingWindow& w, double near_best) {
  const int half = std::min(180, static_cast<int>(std::floor(w.half_width_rad / kDeg + 1e-9)));
  std::vector<double> g;
  for (int k = -half; k <= half; ++k) {
    if (half == 180 && k == 180) continue;
    g.push_back(score(eval.evaluate(ctx, {p, w.center_rad + k * kDeg}), ctx.semantic));
  }
  const std::size_t n = g.size();
  std::size_t best = 0;
  for (std::size_t j = 1; j < n; ++j) {
    if (g[j] > g[best] + 1e-9) best = j;
  }
  const double floor = g[best] * (1.0 - near_best);
  std::size_t lo = best, hi = best;
  while (hi + 1 < n && g[hi + 1] >= floor) ++hi;
  while (lo > 0 && g[lo - 1] >= floor) --lo;
  const int middle = static_cast<int>(lo + (hi - lo) / 2);
  return {wrapAngle(w.center_rad + (middle - half) * kDeg), g[best]};
}

// A room of free space 4 m across, unknown beyond its walls on two sides, a person and
// chairs at one side: headings differ clearly in what they see.
std::unique_ptr<snbv::mapping::SemanticTsdfMap> room(std::mt19937& rng, int clutter) {
  auto map = snbv::testing::makeMap(0.1, 16384);
  fillBox(*map, {-40, -40, -1}, {39, 39, -1}, Fill::kOccupied);
  fillBox(*map, {-40, -40, 0}, {39, -40, 22}, Fill::kOccupied);
  fillBox(*map, {-39, -39, 0}, {15, 25, 22}, Fill::kFree);  // +x beyond 1.5 m and +y beyond 2.5 m unknown
  std::uniform_int_distribution<int> c(-35, 12);
  for (int i = 0; i < clutter; ++i) {
    const int x = c(rng), y = c(rng), h = 2 + (c(rng) & 7);
    fillBox(*map, {x, y, 0}, {x + 2, y + 2, h}, Fill::kOccupied,
            (i & 1) != 0 ? kChair : snbv::kBackgroundClass);
  }
  fillBox(*map, {10, -12, 0}, {11, -9, 17}, Fill::kOccupied, kPerson);
  return map;
}

struct Case {
  Eigen::Vector3d p;
  HeadingWindow window;
};

struct Agreement {
  int cases = 0;
  int near_heading = 0;      ///< within one heading step of the brute-force choice
  int near_or_close = 0;     ///< that, or within near_best + 5 % of the largest gain
  double worst_ratio = 1.0;  ///< exact gain at the chosen heading over the largest
  double ratio_sum = 0.0;
};

// The panorama's choice against the brute force at 1° on three rooms, 6 views each, in
// search (Visible) and acquisition (Semantic), gains as the planner computes them
// (48 x 30 rays), in windows of random centre and width.
Agreement agreement(const snbv::YawConfig& yaw) {
  const snbv::GainConfig gain;
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> pos(-1.6, 1.2);
  std::uniform_real_distribution<double> ang(-3.1, 3.1);
  std::uniform_real_distribution<double> half(0.4, 3.3);
  Agreement a;
  for (int map_i = 0; map_i < 3; ++map_i) {
    auto map = room(rng, 6 * map_i);
    TargetDistanceField field({-60, -60, -5}, {60, 60, 30}, 0.1, 400);
    std::vector<VoxelKey> person;
    for (int y = -12; y <= -9; ++y)
      for (int z = 0; z <= 17; ++z) person.emplace_back(10, y, z);
    field.rebuild(person);
    const PlanningVolume vol = volumeFor(*map, kPerson);
    GainEvaluator eval(snbv::CameraConfig{}, gain, vol.cellCount(), yaw);
    for (const bool semantic : {false, true}) {
      GainContext ctx{&vol, kPerson, &field, semantic, true};
      for (int v = 0; v < 6; ++v) {
        const Case c{{pos(rng), pos(rng), 1.0 + 0.3 * pos(rng)}, {ang(rng), half(rng)}};
        const HeadingChoice chosen = eval.chooseHeading(ctx, c.p, c.window);
        const BruteForce best = bruteForce(eval, ctx, c.p, c.window, yaw.near_best);
        if (best.gain <= 0.0) continue;
        ++a.cases;
        EXPECT_LE(std::fabs(wrapAngle(chosen.yaw_rad - c.window.center_rad)), c.window.half_width_rad + 1e-9);
        const double ratio = score(eval.evaluate(ctx, {c.p, chosen.yaw_rad}), semantic) / best.gain;
        const bool near = std::fabs(wrapAngle(chosen.yaw_rad - best.yaw_rad)) <= yaw.step_deg * kDeg + kDeg;
        a.near_heading += near ? 1 : 0;
        a.near_or_close += near || ratio >= 0.95 - yaw.near_best ? 1 : 0;
        a.worst_ratio = std::min(a.worst_ratio, ratio);
        a.ratio_sum += ratio;
      }
    }
  }
  return a;
}

}  // namespace

TEST(HeadingChoice, PanoramaAgreesWithBruteForceAtOneDegree) {
  // At the shipped resolution (yaw.step_deg, yaw.rows). The exact gain is jagged at 1°
  // (S_refine's f(N_rays) of eq. 6 changes with single rays), so single cases may miss
  // a spike of the brute force; the figures below are those of docs/heading_choice.md.
  const Agreement a = agreement(snbv::YawConfig{});
  ASSERT_GE(a.cases, 24);
  const double mean = a.ratio_sum / a.cases;
  // Within one heading step of the brute force's heading, or within near_best + 5 % of
  // its gain, in at least 90 % of the cases; never below 70 % of its gain; 93 % on average.
  EXPECT_GE(a.near_or_close * 10, a.cases * 9) << a.near_or_close << " of " << a.cases;
  EXPECT_GE(a.worst_ratio, 0.70);
  EXPECT_GE(mean, 0.93);
}

TEST(HeadingChoice, ResolutionSweep) {
  if (std::getenv("SNBV_HEADING_SWEEP") == nullptr)
    GTEST_SKIP() << "set SNBV_HEADING_SWEEP=1 to print the sweep";
  std::printf(
      "| step_deg | rows | cases | within a step | within a step or 5 %% | mean gain ratio | worst |\n");
  std::printf("|---|---|---|---|---|---|---|\n");
  for (const auto& [step, rows] : {std::pair{2.0, 30}, {3.6, 15}, {4.0, 12}, {5.0, 10}, {6.0, 8}}) {
    snbv::YawConfig yaw;
    yaw.step_deg = step;
    yaw.rows = rows;
    const Agreement a = agreement(yaw);
    std::printf("| %.1f | %d | %d | %d | %d | %.3f | %.3f |\n", step, rows, a.cases, a.near_heading,
                a.near_or_close, a.ratio_sum / a.cases, a.worst_ratio);
  }
}

TEST(HeadingChoice, WindowLimitsTheHeadingAndFullCircleFindsTheTarget) {
  // A closed, fully observed room (background walls) with a person to refine (weight 1)
  // at (1.05, −1.05): in acquisition only the person gains.
  auto map = snbv::testing::makeMap(0.1, 16384);
  fillBox(*map, {-30, -30, -1}, {29, 29, 23}, Fill::kOccupied);
  fillBox(*map, {-29, -29, 0}, {28, 28, 22}, Fill::kFree);
  std::vector<VoxelKey> person;
  for (int x = 10; x <= 11; ++x)
    for (int y = -12; y <= -9; ++y)
      for (int z = 0; z <= 17; ++z) {
        snbv::testing::setVoxel(*map, {x, y, z}, Fill::kOccupied, kPerson, 1.0f);
        person.emplace_back(x, y, z);
      }
  TargetDistanceField field({-60, -60, -5}, {60, 60, 30}, 0.1, 400);
  field.rebuild(person);
  const PlanningVolume vol = volumeFor(*map, kPerson);
  GainEvaluator eval(snbv::CameraConfig{}, snbv::GainConfig{}, vol.cellCount(), snbv::YawConfig{});
  GainContext ctx{&vol, kPerson, &field, true, true};
  // A node 1.5 m from the person: with the whole circle reachable, it faces the person.
  const Eigen::Vector3d p(0.0, 0.0, 1.0);
  const double toward = std::atan2(-1.05, 1.1);
  const HeadingChoice full = eval.chooseHeading(ctx, p, {2.5, std::numbers::pi});
  EXPECT_GT(full.score, 0.0);
  EXPECT_LT(std::fabs(wrapAngle(full.yaw_rad - toward)), 10.0 * kDeg) << full.yaw_rad / kDeg;
  // Facing away with only ±20° reachable, it cannot turn to it: it stays in its window.
  const HeadingChoice narrow = eval.chooseHeading(ctx, p, {toward + std::numbers::pi, 20.0 * kDeg});
  EXPECT_LE(std::fabs(wrapAngle(narrow.yaw_rad - (toward + std::numbers::pi))), 20.0 * kDeg + 1e-9);
  // Half turned away, it turns as far towards the person as the window allows.
  const HeadingChoice half = eval.chooseHeading(ctx, p, {toward + 70.0 * kDeg, 40.0 * kDeg});
  EXPECT_NEAR(wrapAngle(half.yaw_rad - toward), 30.0 * kDeg, 4.0 * kDeg) << half.yaw_rad / kDeg;
  // A zero-width window is its centre.
  EXPECT_NEAR(eval.chooseHeading(ctx, p, {0.7, 0.0}).yaw_rad, 0.7, 1e-12);
  // Nothing to gain in any direction (search: nothing unknown in the closed room): the
  // heading stays where it is, on the whole circle as in a window.
  GainContext search = ctx;
  search.semantic = false;
  EXPECT_NEAR(eval.chooseHeading(search, p, {0.7, std::numbers::pi}).yaw_rad, 0.7, 1e-9);
  EXPECT_NEAR(eval.chooseHeading(search, p, {-2.0, 1.0}).yaw_rad, -2.0, 1e-9);
}

TEST(HeadingChoice, DoesNotAllocate) {
  std::mt19937 rng(2);
  auto map = room(rng, 4);
  TargetDistanceField field({-60, -60, -5}, {60, 60, 30}, 0.1, 400);
  field.rebuild(std::vector<VoxelKey>{{10, -10, 5}});
  const PlanningVolume vol = volumeFor(*map, kPerson);
  GainEvaluator eval(snbv::CameraConfig{}, snbv::GainConfig{}, vol.cellCount(), snbv::YawConfig{});
  GainContext ctx{&vol, kPerson, &field, true, true};
  (void)eval.chooseHeading(ctx, {0.0, 0.0, 1.0}, {0.0, std::numbers::pi});  // warm
  snbv::testing::AllocationCounter heap;
  (void)eval.chooseHeading(ctx, {0.5, 0.2, 1.0}, {1.0, std::numbers::pi});
  (void)eval.chooseHeading(ctx, {-0.5, 0.2, 1.2}, {1.0, 0.8});
  EXPECT_EQ(heap.count(), 0u);
}

TEST(HeadingChoice, AcquisitionViewsFaceTheTarget) {
  // A partly observed person (low weight) in a room with chairs; after the first plan
  // the planner is in acquisition, and the views it flies face the person.
  auto map = snbv::testing::makeMap(0.1, 16384);
  fillBox(*map, {-30, -30, -1}, {29, 29, 23}, Fill::kOccupied);
  fillBox(*map, {-29, -29, 0}, {28, 28, 22}, Fill::kFree);
  fillBox(*map, {18, -10, 0}, {24, -6, 8}, Fill::kOccupied, kChair);
  fillBox(*map, {18, 6, 0}, {24, 10, 8}, Fill::kOccupied, kChair);
  for (int z = 0; z <= 17; ++z)
    for (int y = -2; y <= 2; ++y)
      for (int x = 15; x <= 16; ++x) snbv::testing::setVoxel(*map, {x, y, z}, Fill::kOccupied, kPerson, 1.0f);
  // Unknown behind the person and the chairs: what acquisition wants to see.
  fillBox(*map, {17, -12, 0}, {28, 12, 22}, Fill::kFree);
  for (int z = 0; z <= 22; ++z)
    for (int y = -12; y <= 12; ++y)
      for (int x = 25; x <= 28; ++x)
        snbv::testing::setVoxel(*map, {x, y, z}, Fill::kFree, snbv::kBackgroundClass, 0.0f);
  snbv::PlanningConfig c;
  c.bounds.min_m = {-2.4, -2.4, 0.5};
  c.bounds.max_m = {2.4, 2.4, 2.0};
  c.rrt.max_nodes = 120;
  const snbv::ClassId targets[] = {kPerson};
  snbv::ManualClock clock;
  const Eigen::Vector3d person(1.6, 0.05, 0.9);
  double mean[2] = {0.0, 0.0};
  for (const bool choose : {true, false}) {
    c.yaw.choose = choose;
    auto planner = NbvPlanner::create(c, snbv::CameraConfig{}, 0.1, targets, clock);
    ASSERT_TRUE(planner);
    Viewpoint at{{-1.5, -1.0, 1.2}, 1.6};  // the person 75° to the right
    double sum = 0.0;
    int views = 0;
    for (int i = 0; i < 8; ++i) {
      const PlanResult& r = planner.value()->plan(*map, at, snbv::Deadline::never());
      if (!r.status.isOk() || r.mode != Mode::kAcquisition) break;
      const Eigen::Vector3d d = person - r.goal.p_W;
      const double dir =
          std::cos(r.goal.yaw_rad) * d.x() / d.norm() + std::sin(r.goal.yaw_rad) * d.y() / d.norm();
      std::printf("choose %d view %d at (%.2f %.2f %.2f) yaw %.1f deg: directivity %.2f, nodes %zu\n", choose,
                  i, r.goal.p_W.x(), r.goal.p_W.y(), r.goal.p_W.z(), r.goal.yaw_rad / kDeg, dir,
                  r.tree_nodes);
      sum += dir;
      ++views;
      at = r.goal;
    }
    ASSERT_GE(views, 4) << "choose " << choose;
    mean[choose ? 0 : 1] = sum / views;
  }
  EXPECT_GT(mean[0], 0.85) << "views at their chosen headings";
  EXPECT_GT(mean[0], mean[1]) << "views at the sampled (random) yaw";
}

TEST(HeadingChoice, FaceTargetTakesThePlateauHeadingNearestTheTarget) {
  // A well observed person (weight 1) at bearing −44° and a stack of chairs (S_surround)
  // from −15° to +10°, both about 1.5 m away, and a broad plateau (near_best 0.5) round the
  // person. The centroid handed to the evaluator lies at −100°, outside the plateau: with
  // yaw.face_target the plateau's heading nearest it (its edge) is taken, not its middle.
  auto map = snbv::testing::makeMap(0.1, 16384);
  fillBox(*map, {-30, -30, -1}, {29, 29, 23}, Fill::kOccupied);
  fillBox(*map, {-29, -29, 0}, {28, 28, 22}, Fill::kFree);
  std::vector<VoxelKey> person;
  for (int x = 10; x <= 11; ++x)
    for (int y = -11; y <= -10; ++y)
      for (int z = 0; z <= 17; ++z) {
        snbv::testing::setVoxel(*map, {x, y, z}, Fill::kOccupied, kPerson, 1.0f);
        person.emplace_back(x, y, z);
      }
  fillBox(*map, {13, -4, 0}, {18, 2, 15}, Fill::kOccupied, kChair);
  TargetDistanceField field({-60, -60, -5}, {60, 60, 30}, 0.1, 400);
  field.rebuild(person);
  const PlanningVolume vol = volumeFor(*map, kPerson);
  snbv::YawConfig yaw;
  yaw.near_best = 0.5;
  yaw.face_target = false;
  GainEvaluator middle_eval(snbv::CameraConfig{}, snbv::GainConfig{}, vol.cellCount(), yaw);
  yaw.face_target = true;
  GainEvaluator facing_eval(snbv::CameraConfig{}, snbv::GainConfig{}, vol.cellCount(), yaw);
  GainContext ctx{&vol, kPerson, &field, true, true};
  const Eigen::Vector3d p(0.0, 0.0, 1.0);
  const double toward = -100.0 * kDeg;
  ctx.target_centre_W = p + Eigen::Vector3d(1.5 * std::cos(toward), 1.5 * std::sin(toward), -0.1);
  const HeadingWindow window{0.0, std::numbers::pi};
  const HeadingChoice mid = middle_eval.chooseHeading(ctx, p, window);
  const HeadingChoice facing = facing_eval.chooseHeading(ctx, p, window);
  std::printf("plateau middle %.1f deg, facing %.1f deg, the centroid at %.1f deg\n", mid.yaw_rad / kDeg,
              facing.yaw_rad / kDeg, toward / kDeg);
  EXPECT_LT(std::fabs(wrapAngle(facing.yaw_rad - toward)),
            std::fabs(wrapAngle(mid.yaw_rad - toward)) - 10.0 * kDeg);
  // Still a heading of the plateau: within near_best of the best (the middle's score is too).
  const double best = std::max(mid.score, facing.score);
  EXPECT_GE(facing.score, 0.5 * best - 1e-9);
  // Without a centroid, or in search, facing changes nothing.
  GainContext no_centre = ctx;
  no_centre.target_centre_W = Eigen::Vector3d::Constant(NAN);
  EXPECT_DOUBLE_EQ(facing_eval.chooseHeading(no_centre, p, window).yaw_rad, mid.yaw_rad);
  GainContext search = ctx;
  search.semantic = false;
  EXPECT_DOUBLE_EQ(facing_eval.chooseHeading(search, p, window).yaw_rad,
                   middle_eval.chooseHeading(search, p, window).yaw_rad);
}
