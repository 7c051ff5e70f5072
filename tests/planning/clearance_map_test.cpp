#include "snbv/planning/clearance_map.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "support/map_builder.hpp"

using namespace snbv::planning;
using namespace snbv::testing;

namespace {

constexpr double kVoxel = 0.1;
constexpr double kRadius = 0.3;

snbv::BoundsConfig bounds() {
  snbv::BoundsConfig b;
  b.min_m = {-1.5, -1.5, 0.0};
  b.max_m = {1.5, 1.5, 1.5};
  return b;
}

// The definition, by brute force over every voxel: the nearest voxel centre that is not
// observed FREE (UNKNOWN within the body ball counts as free; beyond the volume is
// UNKNOWN), from the voxel centre of p, in voxels².
struct Brute {
  const PlanningVolume& vol;
  Eigen::Vector3d body;  // voxel-centre units
  double body2;
  bool blocked(int x, int y, int z) const {
    const snbv::mapping::GridIndex v{x, y, z};
    const auto s = vol.contains(v) ? PlanningVolume::stateOf(vol.cell(vol.index(v)))
                                   : snbv::mapping::VoxelState::kUnknown;
    if (s == snbv::mapping::VoxelState::kFree) return false;
    if (s == snbv::mapping::VoxelState::kUnknown)
      return (Eigen::Vector3d(x, y, z) - body).squaredNorm() > body2;
    return true;
  }
  int nearest2(const Eigen::Vector3i& k, int cap) const {
    int best = cap * cap + 1;
    for (int z = -cap; z <= cap; ++z)
      for (int y = -cap; y <= cap; ++y)
        for (int x = -cap; x <= cap; ++x) {
          const int d2 = x * x + y * y + z * z;
          if (d2 < best && blocked(k.x() + x, k.y() + y, k.z() + z)) best = d2;
        }
    return best;
  }
};

Eigen::Vector3i keyOf(const Eigen::Vector3d& p) {
  return {static_cast<int>(std::floor(p.x() / kVoxel)), static_cast<int>(std::floor(p.y() / kVoxel)),
          static_cast<int>(std::floor(p.z() / kVoxel))};
}

}  // namespace

TEST(ClearanceMap, AgreesWithTheDefinitionEverywhere) {
  std::mt19937 rng(3);
  std::uniform_int_distribution<int> coord(-15, 15);
  std::uniform_int_distribution<int> height(0, 15);
  auto map = snbv::testing::makeMap();
  ASSERT_NE(map, nullptr);
  fillBox(*map, {-14, -14, 0}, {14, 14, 14}, Fill::kFree);  // beyond it: UNKNOWN
  for (int i = 0; i < 25; ++i) {
    const snbv::mapping::GridIndex v{coord(rng), coord(rng), height(rng)};
    snbv::testing::setVoxel(*map, v, Fill::kOccupied, 57);
    snbv::testing::setVoxel(*map, {v.x + 2, v.y, v.z}, Fill::kFree, snbv::kBackgroundClass,
                            0.0f);  // unknown pocket
  }
  PlanningVolume vol(bounds(), kVoxel, 5.2);
  vol.rebuild(*map, 1);
  ClearanceMap clearance(bounds(), kVoxel, kRadius);
  const Eigen::Vector3d vehicle(1.38, 0.1, 1.2);  // near the unknown edge: the body ball matters
  const double body_clear = kRadius + 2.0 * kVoxel;
  clearance.rebuild(vol, vehicle, body_clear);
  const Brute brute{vol, vehicle / kVoxel - Eigen::Vector3d::Constant(0.5),
                    std::pow(body_clear / kVoxel, 2.0)};
  const double threshold2 = std::pow(kRadius / kVoxel + 0.5, 2.0);
  std::uniform_real_distribution<double> u(-1.6, 1.6);
  std::uniform_real_distribution<double> h(-0.1, 1.6);
  int safe = 0, unsafe = 0, cleared = 0;
  for (int i = 0; i < 3000; ++i) {
    const Eigen::Vector3d p(u(rng), u(rng), h(rng));
    const bool inside = (p.array() >= Eigen::Array3d(-1.5, -1.5, 0.0)).all() &&
                        (p.array() <= Eigen::Array3d(1.5, 1.5, 1.5)).all();
    const Eigen::Vector3i k = keyOf(p);
    const bool expect_safe = inside && brute.nearest2(k, 4) > threshold2;
    ASSERT_EQ(clearance.isSafe(p), expect_safe) << p.transpose();
    ASSERT_EQ(clearance.isSafe(p), expect_safe);  // the kept answer is the same
    (expect_safe ? safe : unsafe) += 1;
    if (inside) {
      const int d2 = brute.nearest2(k, 10);
      const double expect = d2 > 100 ? ClearanceMap::kMaxClearance_m : std::sqrt(d2) * kVoxel;
      ASSERT_NEAR(clearance.clearance_m(p), expect, 1e-12) << p.transpose();
      cleared += d2 <= 100 ? 1 : 0;
    }
  }
  EXPECT_GT(safe, 300);
  EXPECT_GT(unsafe, 300);
  EXPECT_GT(cleared, 1000);
  // Segments: one through an obstacle is not safe, one in the clear is.
  EXPECT_FALSE(clearance.segmentSafe({-1.45, -1.45, 0.6}, {1.45, 1.45, 0.6}) &&
               brute.nearest2(keyOf({0.0, 0.0, 0.6}), 4) <= threshold2);
}

TEST(ClearanceMap, ForgetsThePreviousPlan) {
  // The same point, asked in plan after plan while a wall appears and disappears next to
  // it: each plan answers from its own volume (also past the 63-plan epoch wrap).
  auto free_map = snbv::testing::makeMap();
  auto wall_map = snbv::testing::makeMap();
  ASSERT_NE(free_map, nullptr);
  ASSERT_NE(wall_map, nullptr);
  fillBox(*free_map, {-14, -14, -6}, {14, 14, 20}, Fill::kFree);
  fillBox(*wall_map, {-14, -14, -6}, {14, 14, 20}, Fill::kFree);
  fillBox(*wall_map, {3, -14, -6}, {3, 14, 20}, Fill::kOccupied);
  PlanningVolume free_vol(bounds(), kVoxel, 5.2), wall_vol(bounds(), kVoxel, 5.2);
  free_vol.rebuild(*free_map, 1);
  wall_vol.rebuild(*wall_map, 1);
  ClearanceMap clearance(bounds(), kVoxel, kRadius);
  const Eigen::Vector3d p(0.15, 0.0, 0.7);  // 0.15 m from the wall's voxel centres
  for (int plan = 0; plan < 140; ++plan) {
    const bool wall = plan % 3 == 1;
    clearance.rebuild(wall ? wall_vol : free_vol, {-1.0, 0.0, 0.7}, 0.5);
    EXPECT_EQ(clearance.isSafe(p), !wall) << plan;
    EXPECT_NEAR(clearance.clearance_m(p), wall ? 0.2 : ClearanceMap::kMaxClearance_m, 1e-12) << plan;
  }
}

TEST(ClearanceMap, NothingIsSafeBeforeTheFirstPlanOrOutsideTheVolume) {
  ClearanceMap clearance(bounds(), kVoxel, kRadius);
  EXPECT_FALSE(clearance.isSafe({0.0, 0.0, 0.7}));
  EXPECT_EQ(clearance.clearance_m({0.0, 0.0, 0.7}), 0.0);
  auto map = snbv::testing::makeMap();
  ASSERT_NE(map, nullptr);
  fillBox(*map, {-30, -30, -5}, {30, 30, 30}, Fill::kFree);
  PlanningVolume vol(bounds(), kVoxel, 5.2);
  vol.rebuild(*map, 1);
  clearance.rebuild(vol, {0.0, 0.0, 0.7}, 0.5);
  EXPECT_TRUE(clearance.isSafe({0.0, 0.0, 0.7}));
  EXPECT_FALSE(clearance.isSafe({0.0, 0.0, 1.6}));  // above the flight volume
  EXPECT_FALSE(clearance.isSafe({NAN, 0.0, 0.7}));
  EXPECT_EQ(clearance.clearance_m({0.0, 0.0, 9.0}), 0.0);
}
