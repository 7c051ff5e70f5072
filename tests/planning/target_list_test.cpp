#include "snbv/planning/target_list.hpp"

#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "snbv/testing/allocation_counter.hpp"

using snbv::planning::TargetDistanceField;
using snbv::planning::TargetList;
using snbv::planning::VoxelKey;

namespace {

std::vector<VoxelKey> blob(const VoxelKey& corner, int nx, int ny, int nz) {
  std::vector<VoxelKey> out;
  for (int z = 0; z < nz; ++z)
    for (int y = 0; y < ny; ++y)
      for (int x = 0; x < nx; ++x) out.push_back(corner + VoxelKey(x, y, z));
  return out;
}

}  // namespace

TEST(TargetList, FirstSightTakesTheLargestComponent) {
  TargetList list(1000, 0.1, 4.0);
  auto big = blob({10, 10, 0}, 3, 3, 3);    // 27 voxels
  auto small = blob({40, 40, 0}, 2, 2, 1);  // 4 voxels, far away
  std::vector<VoxelKey> candidates = small;
  candidates.insert(candidates.end(), big.begin(), big.end());
  EXPECT_EQ(list.update(candidates), 27u);
  EXPECT_NEAR(list.seed_W().x(), 1.15, 1e-9);  // centre of voxels 10..12 at 0.1 m
  EXPECT_EQ(list.stats().rejected_detached, 4u);
}

TEST(TargetList, GrowsOnlyByTouchingComponents) {
  TargetList list(1000, 0.1, 4.0);
  ASSERT_EQ(list.update(blob({10, 10, 0}, 3, 3, 3)), 27u);
  // A new slab touching the cluster (diagonally) joins; a second instance elsewhere does not.
  auto grow = blob({13, 13, 3}, 2, 2, 1);
  auto other = blob({30, 10, 0}, 3, 3, 3);
  std::vector<VoxelKey> candidates = blob({10, 10, 0}, 3, 3, 3);
  candidates.insert(candidates.end(), grow.begin(), grow.end());
  candidates.insert(candidates.end(), other.begin(), other.end());
  EXPECT_EQ(list.update(candidates), 31u);
  // Voxels no longer among the candidates stay listed.
  EXPECT_EQ(list.update(grow), 31u);
  list.clear();
  EXPECT_TRUE(list.empty());
}

TEST(TargetList, CompactExtentBoundsAConnectedBridge) {
  TargetList list(10000, 0.1, 1.0);  // 1 m extent
  // A long connected bar: only the part within 1 m of the seed centroid is admitted
  // once the list exists.
  ASSERT_GT(list.update(blob({0, 0, 0}, 3, 3, 3)), 0u);
  std::vector<VoxelKey> bar = blob({0, 0, 0}, 60, 1, 1);
  list.update(bar);
  for (const auto& k : list.voxels()) {
    const Eigen::Vector3d c = (k.cast<double>().array() + 0.5).matrix() * 0.1;
    EXPECT_LE((c - list.seed_W()).norm(), 1.0 + 1e-9);
  }
  EXPECT_GT(list.stats().rejected_far, 0u);
}

TEST(TargetList, CapacityIsCountedAndUpdateDoesNotAllocate) {
  TargetList list(50, 0.1, 10.0);
  const auto cube = blob({0, 0, 0}, 5, 5, 5);  // 125 candidates
  snbv::testing::AllocationCounter heap;
  const std::size_t n = list.update(cube);
  const auto allocations = heap.count();
  EXPECT_LE(n, 50u);
  EXPECT_GT(list.stats().overflow, 0u);
  EXPECT_EQ(allocations, 0u);
}

TEST(TargetDistanceField, EqualsBruteForceEverywhere) {
  std::mt19937 rng(3);
  std::uniform_int_distribution<int> coord(0, 29);
  TargetDistanceField field({0, 0, 0}, {29, 24, 14}, 0.1, 100);
  std::vector<VoxelKey> targets;
  for (int i = 0; i < 40; ++i) targets.emplace_back(coord(rng), coord(rng) % 25, coord(rng) % 15);
  field.rebuild(targets);
  for (int z = 0; z < 15; ++z)
    for (int y = 0; y < 25; ++y)
      for (int x = 0; x < 30; ++x) {
        const VoxelKey k(x, y, z);
        ASSERT_NEAR(field.distance_m(k), field.bruteForceDistance_m(k), 1e-6) << x << " " << y << " " << z;
      }
  // Outside the box: still exact.
  EXPECT_NEAR(field.distance_m({-5, 3, 3}), field.bruteForceDistance_m({-5, 3, 3}), 1e-12);
}

TEST(TargetDistanceField, NoTargetsIsInfinitelyFar) {
  TargetDistanceField field({0, 0, 0}, {9, 9, 9}, 0.1, 10);
  field.rebuild({});
  EXPECT_TRUE(std::isinf(field.distance_m({1, 2, 3})));
}

TEST(TargetDistanceField, TargetOutsideTheBoxIsNotMissed) {
  TargetDistanceField field({0, 0, 0}, {9, 9, 9}, 0.1, 10);
  const std::vector<VoxelKey> targets{{-3, 0, 0}};
  field.rebuild(targets);
  EXPECT_NEAR(field.distance_m({0, 0, 0}), 0.3, 1e-12);
}

TEST(TargetDistanceField, RebuildDoesNotAllocate) {
  TargetDistanceField field({0, 0, 0}, {49, 49, 19}, 0.1, 1000);
  const auto targets = blob({20, 20, 5}, 4, 4, 4);
  snbv::testing::AllocationCounter heap;
  field.rebuild(targets);
  const auto allocations = heap.count();
  EXPECT_EQ(allocations, 0u);
  EXPECT_NEAR(field.distance_m({20, 20, 5}), 0.0, 1e-12);
  EXPECT_NEAR(field.distance_m({30, 20, 5}), 0.7, 1e-6);
}
