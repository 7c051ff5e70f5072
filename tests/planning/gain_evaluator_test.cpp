#include "snbv/planning/gain_evaluator.hpp"

#include <gtest/gtest.h>

#include <random>

#include "snbv/testing/allocation_counter.hpp"
#include "support/map_builder.hpp"

using namespace snbv::planning;
using namespace snbv::testing;

namespace {

snbv::GainConfig smallGrid() {
  snbv::GainConfig g;
  g.ray_columns = 24;
  g.ray_rows = 16;
  g.lambda_1 = 0.7;
  g.lambda_2 = 1.3;
  return g;
}

// A snapshot over ±2 m around the origin plus the ray length, as the planner makes it.
PlanningVolume volumeFor(const snbv::mapping::SemanticTsdfMap& map, snbv::ClassId target) {
  snbv::BoundsConfig b;
  b.min_m = {-2.0, -2.0, -0.5};
  b.max_m = {2.0, 2.0, 1.5};
  PlanningVolume v(b, 0.1, 5.0 + 0.2);
  v.rebuild(map, target);
  return v;
}

void expectSame(const NodeGain& fast, const NodeGain& ref) {
  EXPECT_EQ(fast.visible, ref.visible);
  EXPECT_NEAR(fast.semantic.unknown, ref.semantic.unknown, 1e-9);
  EXPECT_NEAR(fast.semantic.refine, ref.semantic.refine, 1e-9);
  EXPECT_NEAR(fast.semantic.surround, ref.semantic.surround, 1e-9);
}

}  // namespace

TEST(RayGrid, RgbRaysAreTheCentralSubset) {
  const auto grid = RayGrid::make(snbv::CameraConfig{}, smallGrid());
  ASSERT_EQ(grid.dirs_B.size(), 24u * 16u);
  std::size_t rgb = 0;
  for (std::size_t i = 0; i < grid.dirs_B.size(); ++i) {
    EXPECT_NEAR(grid.dirs_B[i].norm(), 1.0f, 1e-6f);
    EXPECT_GT(grid.dirs_B[i].x(), 0.0f);  // all forward
    rgb += grid.in_rgb[i];
  }
  // tan(34°)/tan(43.5°) ≈ 0.71 of the columns, tan(21°)/tan(29°) ≈ 0.69 of the rows.
  EXPECT_GT(rgb, grid.dirs_B.size() * 4 / 10);
  EXPECT_LT(rgb, grid.dirs_B.size() * 6 / 10);
}

TEST(GainEvaluator, FreeSpaceUpToAWallSeesNothingUnknown) {
  auto map = snbv::testing::makeMap();
  ASSERT_NE(map, nullptr);
  // Free box around the view, a wall 2 m ahead (x = 20 in voxels) filling the frustum.
  fillBox(*map, {-10, -30, -20}, {19, 30, 30}, Fill::kFree);
  fillBox(*map, {20, -30, -20}, {20, 30, 30}, Fill::kOccupied, kChair);
  const PlanningVolume vol = volumeFor(*map, kPerson);
  GainEvaluator eval(snbv::CameraConfig{}, smallGrid(), vol.cellCount());
  GainContext ctx{&vol, kPerson, nullptr, true};
  const Viewpoint vp{{0.05, 0.05, 0.55}, 0.0};
  const NodeGain g = eval.evaluate(ctx, vp);
  EXPECT_EQ(g.visible, 0.0);
  // Chair voxels are surroundings, but with L_tgt empty their discount is exp(−∞) = 0.
  EXPECT_EQ(g.semantic.total(), 0.0);
  // Turned around (yaw π) it looks into the unknown beyond x = −10 voxels.
  const NodeGain back = eval.evaluate(ctx, {{0.05, 0.05, 0.55}, 3.14159});
  EXPECT_GT(back.visible, 0.0);
  expectSame(back, referenceGain(*map, ctx, eval.rays(), smallGrid(), {{0.05, 0.05, 0.55}, 3.14159}));
}

TEST(GainEvaluator, TargetVoxelsAreRefinedAndSurroundingsDiscounted) {
  auto map = snbv::testing::makeMap();
  ASSERT_NE(map, nullptr);
  fillBox(*map, {-5, -30, -20}, {19, 30, 30}, Fill::kFree);
  fillBox(*map, {20, -30, -20}, {20, 30, 30}, Fill::kOccupied, kChair);  // wall of chairs
  fillBox(*map, {20, -2, 3}, {20, 2, 7}, Fill::kOccupied, kPerson);      // a person patch on it
  TargetDistanceField field({0, -40, -20}, {40, 40, 40}, 0.1, 100);
  std::vector<VoxelKey> targets;
  for (int y = -2; y <= 2; ++y)
    for (int z = 3; z <= 7; ++z) targets.emplace_back(20, y, z);
  field.rebuild(targets);
  const PlanningVolume vol = volumeFor(*map, kPerson);
  GainEvaluator eval(snbv::CameraConfig{}, smallGrid(), vol.cellCount());
  GainContext ctx{&vol, kPerson, &field, true};
  const Viewpoint vp{{0.05, 0.05, 0.55}, 0.0};
  const NodeGain g = eval.evaluate(ctx, vp);
  EXPECT_GT(g.semantic.refine, 0.0);
  EXPECT_GT(g.semantic.surround, 0.0);
  EXPECT_EQ(g.semantic.unknown, 0.0);  // nothing unknown in view
  expectSame(g, referenceGain(*map, ctx, eval.rays(), smallGrid(), vp));
  // Without semantics only the visibility gain is computed.
  GainContext search = ctx;
  search.semantic = false;
  EXPECT_EQ(eval.evaluate(search, vp).semantic.total(), 0.0);
}

TEST(GainEvaluator, EqualsReferenceOnRandomMaps) {
  std::mt19937 rng(11);
  std::uniform_int_distribution<int> coord(-25, 25);
  std::uniform_int_distribution<int> kind(0, 9);
  for (int trial = 0; trial < 4; ++trial) {
    auto map = snbv::testing::makeMap();
    ASSERT_NE(map, nullptr);
    // Mostly free space with random occupied voxels of three classes and unknown holes.
    fillBox(*map, {-25, -25, -8}, {25, 25, 12}, Fill::kFree);
    for (int i = 0; i < 4000; ++i) {
      const snbv::mapping::GridIndex v{coord(rng), coord(rng), coord(rng) % 10};
      const int k = kind(rng);
      if (k < 2) {
        snbv::testing::setVoxel(*map, v, Fill::kOccupied, kPerson);
      } else if (k < 4) {
        snbv::testing::setVoxel(*map, v, Fill::kOccupied, kChair);
      } else if (k < 6) {
        snbv::testing::setVoxel(*map, v, Fill::kOccupied, snbv::kBackgroundClass);
      } else {
        snbv::testing::setVoxel(*map, v, Fill::kFree, snbv::kBackgroundClass, 0.0f);  // weight 0: UNKNOWN
      }
    }
    TargetDistanceField field({-30, -30, -10}, {30, 30, 15}, 0.1, 1000);
    std::vector<VoxelKey> targets;
    for (int i = 0; i < 30; ++i) targets.emplace_back(coord(rng), coord(rng), coord(rng) % 10);
    field.rebuild(targets);
    const PlanningVolume vol = volumeFor(*map, kPerson);
    GainEvaluator eval(snbv::CameraConfig{}, smallGrid(), vol.cellCount());
    GainContext ctx{&vol, kPerson, &field, true};
    std::uniform_real_distribution<double> pos(-1.5, 1.5);
    std::uniform_real_distribution<double> yaw(-3.14, 3.14);
    for (int v = 0; v < 8; ++v) {
      const Viewpoint vp{{pos(rng), pos(rng), 0.5 + 0.3 * pos(rng)}, yaw(rng)};
      expectSame(eval.evaluate(ctx, vp), referenceGain(*map, ctx, eval.rays(), smallGrid(), vp));
    }
  }
}

TEST(GainEvaluator, EvaluateDoesNotAllocate) {
  auto map = snbv::testing::makeMap();
  ASSERT_NE(map, nullptr);
  fillBox(*map, {-10, -10, -5}, {10, 10, 10}, Fill::kFree);
  const PlanningVolume vol = volumeFor(*map, kPerson);
  GainEvaluator eval(snbv::CameraConfig{}, snbv::GainConfig{}, vol.cellCount());
  GainContext ctx{&vol, kPerson, nullptr, true};
  (void)eval.evaluate(ctx, {{0, 0, 0.5}, 0.0});  // warm-up
  snbv::testing::AllocationCounter heap;
  double sum = 0.0;
  for (int i = 0; i < 10; ++i) sum += eval.evaluate(ctx, {{0, 0, 0.5}, 0.3 * i}).visible;
  const auto allocations = heap.count();
  EXPECT_GT(sum, 0.0);
  EXPECT_EQ(allocations, 0u);
}

TEST(GainEvaluator, SkippingTheFreeSpaceAroundTheViewKeepsTheGains) {
  // A large free room with scattered objects and unknown pockets beyond 1 m of the views:
  // starting the rays at the edge of the free cube must not change the gains beyond
  // float tie-breaking at voxel corners.
  std::mt19937 rng(5);
  std::uniform_int_distribution<int> coord(-30, 30);
  auto map = snbv::testing::makeMap();
  ASSERT_NE(map, nullptr);
  fillBox(*map, {-30, -30, -8}, {30, 30, 20}, Fill::kFree);
  fillBox(*map, {-30, -30, -9}, {30, 30, -9}, Fill::kOccupied, snbv::kBackgroundClass);  // floor
  for (int i = 0; i < 600; ++i) {
    const snbv::mapping::GridIndex v{coord(rng), coord(rng), coord(rng) % 12};
    if (std::abs(v.x) < 20 && std::abs(v.y) < 20) continue;  // keep the middle free
    snbv::testing::setVoxel(*map, v, Fill::kOccupied, i % 3 == 0 ? kPerson : kChair);
    snbv::testing::setVoxel(*map, {v.x + 1, v.y, v.z}, Fill::kFree, snbv::kBackgroundClass, 0.0f);  // unknown
  }
  TargetDistanceField field({-40, -40, -12}, {40, 40, 20}, 0.1, 100);
  field.rebuild(std::vector<VoxelKey>{{25, 3, 4}, {25, 4, 4}});
  const PlanningVolume vol = volumeFor(*map, kPerson);
  GainEvaluator eval(snbv::CameraConfig{}, snbv::GainConfig{}, vol.cellCount());
  ASSERT_GE(vol.freeRadius({0.0f, 0.0f, 0.5f}, 2.5f), 0.8f);
  std::uniform_real_distribution<double> yaw(-3.14, 3.14);
  for (int k = 0; k < 8; ++k) {
    const Viewpoint vp{{0.03 * k, -0.02 * k, 0.5}, yaw(rng)};
    GainContext ctx{&vol, kPerson, &field, true, false};
    const auto v0 = eval.voxelsVisited();
    const NodeGain full = eval.evaluate(ctx, vp);
    const auto v1 = eval.voxelsVisited();
    ctx.skip_free_start = true;
    const NodeGain skipped = eval.evaluate(ctx, vp);
    const auto v2 = eval.voxelsVisited();
    EXPECT_LT(v2 - v1, (v1 - v0) * 9 / 10);  // the skip saved steps
    EXPECT_GT(full.visible, 0.0);
    EXPECT_NEAR(skipped.visible, full.visible, 0.005 * full.visible + 1.0);
    EXPECT_NEAR(skipped.semantic.unknown, full.semantic.unknown, 0.005 * full.semantic.unknown + 1e-6);
    EXPECT_NEAR(skipped.semantic.surround, full.semantic.surround, 0.005 * full.semantic.surround + 1e-6);
    EXPECT_NEAR(skipped.semantic.refine, full.semantic.refine, 0.02 * full.semantic.refine + 1e-6);
  }
}

TEST(PlanningVolume, TheBrickWalkStopsAtTheFirstBrickThatIsNotAllFree) {
  // Free space with scattered OCCUPIED and UNKNOWN cells. For random rays, freeRunEnd()
  // must agree with a brute-force march (1 mm steps) on where the ray first enters a
  // brick that is not all FREE: never later (that would skip a cell with a gain), and
  // not earlier beyond the march's resolution, but for rays that graze a brick corner.
  std::mt19937 rng(11);
  auto map = snbv::testing::makeMap();
  ASSERT_NE(map, nullptr);
  fillBox(*map, {-40, -40, -12}, {40, 40, 20}, Fill::kFree);
  std::uniform_int_distribution<int> coord(-40, 40);
  for (int i = 0; i < 300; ++i) {
    const snbv::mapping::GridIndex v{coord(rng), coord(rng), coord(rng) % 12};
    if (i % 2 == 0) {
      snbv::testing::setVoxel(*map, v, Fill::kOccupied, kChair);
    } else {
      snbv::testing::setVoxel(*map, v, Fill::kFree, snbv::kBackgroundClass, 0.0f);  // unknown
    }
  }
  const PlanningVolume vol = volumeFor(*map, kPerson);
  const auto brickFreeAt = [&](const Eigen::Vector3f& p) {
    const snbv::mapping::GridIndex v = vol.voxelIndexOf(p);
    return vol.brickFree(v.x - vol.minKey().x(), v.y - vol.minKey().y(), v.z - vol.minKey().z());
  };
  std::uniform_real_distribution<float> unit(-1.0f, 1.0f);
  constexpr float kRange = 5.0f;
  int rays = 0, stopped = 0, disagree = 0;
  for (int k = 0; k < 2000; ++k) {
    const Eigen::Vector3f origin(0.3f * unit(rng), 0.3f * unit(rng), 0.5f + 0.3f * unit(rng));
    Eigen::Vector3f dir(unit(rng), unit(rng), 0.5f * unit(rng));
    if (dir.norm() < 0.1f) continue;
    dir.normalize();
    ++rays;
    const float t_run = vol.freeRunEnd(origin, dir, kRange);
    float t_brute = INFINITY;
    for (float t = 0.0f; t <= kRange; t += 0.001f) {
      if (!brickFreeAt(origin + t * dir)) {
        t_brute = t;
        break;
      }
    }
    if (t_run <= kRange) ++stopped;
    if (!(t_run <= kRange) && !(t_brute <= kRange)) continue;  // all FREE to the end: both agree
    if (std::fabs(t_run - t_brute) > 0.002f) ++disagree;
    EXPECT_LE(t_run, t_brute + 0.002f) << "ray " << k << " skipped a brick that is not all FREE";
  }
  EXPECT_GT(stopped, rays / 4);     // the scene stops many rays...
  EXPECT_LT(stopped, rays);         // ...but not all
  EXPECT_LE(disagree, rays / 200);  // corner grazes only
}

TEST(GainEvaluator, UnknownOutsideTheExploredSpaceGainsNothing) {
  // Free up to x = −1 m (−10 voxels), unknown beyond. The explored space V ends at
  // x = −1.5 m: looking back, only the unknown voxels with x in [−15, −11] count, in both
  // evaluators; without V every unknown voxel up to the ray length counts.
  auto map = snbv::testing::makeMap();
  ASSERT_NE(map, nullptr);
  fillBox(*map, {-10, -30, -20}, {19, 30, 30}, Fill::kFree);
  const PlanningVolume vol = volumeFor(*map, kPerson);
  GainEvaluator eval(snbv::CameraConfig{}, smallGrid(), vol.cellCount());
  const Viewpoint vp{{0.05, 0.05, 0.55}, 3.14159};
  GainContext all{&vol, kPerson, nullptr, true};
  GainContext inside = all;
  inside.count_min = {-15, -100, -100};
  inside.count_max = {100, 100, 100};
  const NodeGain everywhere = eval.evaluate(all, vp);
  const NodeGain within = eval.evaluate(inside, vp);
  EXPECT_GT(within.visible, 0.0);
  EXPECT_LT(within.visible, 0.5 * everywhere.visible);  // 5 of the ~39 voxels beyond the free space
  expectSame(within, referenceGain(*map, inside, eval.rays(), smallGrid(), vp));
  // With the whole view inside a V that ends at the free space, nothing is left to see.
  inside.count_min = {-10, -100, -100};
  EXPECT_EQ(eval.evaluate(inside, vp).visible, 0.0);
  EXPECT_EQ(referenceGain(*map, inside, eval.rays(), smallGrid(), vp).visible, 0.0);
}
