// Storage, the state rule, the pool-full policy and the queries of SemanticTsdfMap.
#include "snbv/mapping/map.hpp"

#include <gtest/gtest.h>

#include <random>
#include <unordered_map>

#include "snbv/testing/allocation_counter.hpp"
#include "test_map.hpp"

namespace snbv::mapping {
namespace {

using snbv::testing::AllocationCounter;

using testing::makeMap;

MappingConfig smallConfig(std::int64_t pool_blocks = 64) {
  return testing::mapConfig(0.1, pool_blocks, 256, 256);
}

TEST(VoxelState, OneRuleDecidesUnknownFreeOccupied) {
  const StateThresholds t{1e-3f, 0.1f};
  EXPECT_EQ(voxelState({0.0f, 0.0f}, t), VoxelState::kUnknown);
  EXPECT_EQ(voxelState({0.0f, 0.9e-3f}, t), VoxelState::kUnknown);
  EXPECT_EQ(voxelState({0.0f, 1e-3f}, t), VoxelState::kOccupied);
  EXPECT_EQ(voxelState({0.0999f, 1.0f}, t), VoxelState::kOccupied);
  EXPECT_EQ(voxelState({-0.0999f, 1.0f}, t), VoxelState::kOccupied);
  EXPECT_EQ(voxelState({0.1f, 1.0f}, t), VoxelState::kFree);
  EXPECT_EQ(voxelState({-0.2f, 1.0f}, t), VoxelState::kFree);
  EXPECT_EQ(voxelState({0.0f, std::numeric_limits<float>::quiet_NaN()}, t), VoxelState::kUnknown);
  // Variant: the observed layer behind the surface is OCCUPIED too.
  const StateThresholds behind{1e-3f, 0.1f, true};
  EXPECT_EQ(voxelState({-0.2f, 1.0f}, behind), VoxelState::kOccupied);
  EXPECT_EQ(voxelState({-0.0999f, 1.0f}, behind), VoxelState::kOccupied);
  EXPECT_EQ(voxelState({0.0999f, 1.0f}, behind), VoxelState::kOccupied);
  EXPECT_EQ(voxelState({0.1f, 1.0f}, behind), VoxelState::kFree);
  EXPECT_EQ(voxelState({-0.2f, 0.0f}, behind), VoxelState::kUnknown);
}

TEST(MapCreate, RejectsBadConfig) {
  MappingConfig c = smallConfig();
  c.block_voxels = 9;
  EXPECT_FALSE(SemanticTsdfMap::create(c).hasValue());
  c = smallConfig();
  c.evict_distance_m = 1.0;  // inside the 5 m frustum
  EXPECT_FALSE(SemanticTsdfMap::create(c).hasValue());
  c = smallConfig();
  c.occupied_band_voxels = 4.0;  // beyond τ = 3 voxels
  EXPECT_FALSE(SemanticTsdfMap::create(c).hasValue());
}

TEST(BlockHash, MatchesAStdMapUnderRandomInsertEraseWithoutAllocating) {
  BlockHash hash(500);
  std::unordered_map<std::uint64_t, std::uint32_t> reference;
  reference.reserve(2000);
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> coord(-12, 12);
  const auto key = [](const GridIndex& g) {
    return (static_cast<std::uint64_t>(g.x + 100) << 32) | (static_cast<std::uint64_t>(g.y + 100) << 16) |
           static_cast<std::uint64_t>(g.z + 100);
  };
  std::vector<GridIndex> ops(20000);
  for (auto& g : ops) g = {coord(rng), coord(rng), coord(rng) % 4};
  std::uint64_t mismatches = 0;
  std::uint64_t heap_count = 0;
  {
    for (std::size_t i = 0; i < ops.size(); ++i) {
      const GridIndex g = ops[i];
      AllocationCounter heap;
      const bool do_erase = (i % 3) == 0;
      bool ok_hash = false;
      if (do_erase) {
        ok_hash = hash.erase(g);
      } else {
        ok_hash = hash.insert(g, static_cast<std::uint32_t>(i));
      }
      const std::uint32_t found = hash.find(g);
      heap_count += heap.count();
      if (do_erase) {
        const bool ok_ref = reference.erase(key(g)) > 0;
        mismatches += (ok_hash != ok_ref) || found != kNoSlot;
      } else if (ok_hash) {
        reference[key(g)] = static_cast<std::uint32_t>(i);
        mismatches += found != static_cast<std::uint32_t>(i);
      } else {
        mismatches += reference.size() < hash.maxEntries();  // refused only when full
      }
      mismatches += reference.size() != hash.size();
    }
  }
  EXPECT_EQ(mismatches, 0u);
  EXPECT_EQ(heap_count, 0u);
  // Every key the reference holds is found with its slot.
  for (const auto& g : ops) {
    const auto it = reference.find(key(g));
    EXPECT_EQ(hash.find(g), it == reference.end() ? kNoSlot : it->second);
  }
}

TEST(BlockHash, FullTableRefusesAndKeysOutsideTheGridAreRefused) {
  BlockHash hash(4);
  for (int i = 0; i < 4; ++i) EXPECT_TRUE(hash.insert({i, 0, 0}, static_cast<std::uint32_t>(i)));
  EXPECT_FALSE(hash.insert({9, 9, 9}, 9));
  EXPECT_TRUE(hash.insert({2, 0, 0}, 22));  // overwrite still works when full
  EXPECT_EQ(hash.find({2, 0, 0}), 22u);
  EXPECT_FALSE(hash.insert({1 << 21, 0, 0}, 1));
  EXPECT_EQ(hash.find({1 << 21, 0, 0}), kNoSlot);
}

TEST(MapPool, FullPoolEvictsFarthestUnprotectedBlocksAndCountsIt) {
  MappingConfig c = smallConfig(16);
  c.evict_batch_blocks = 4;
  c.evict_distance_m = 6.0;
  auto map = makeMap(c);
  const Eigen::Vector3f vehicle(0.0f, 0.0f, 0.0f);
  // 16 blocks along x; block i has its centre at 0.4 + 0.8 i m: blocks 8..15 lie beyond 6 m.
  for (int i = 0; i < 16; ++i) ASSERT_NE(map->allocateBlock({i, 0, 0}, vehicle), kNoSlot);
  const Aabb keep{{11.3f, 0.0f, 0.0f}, {12.7f, 0.7f, 0.7f}};  // protects blocks 14 and 15
  ASSERT_TRUE(map->setProtectedRegions({&keep, 1}).isOk());
  AllocationCounter heap;
  const std::uint32_t slot = map->allocateBlock({0, 5, 0}, vehicle);
  const std::uint64_t allocations = heap.count();
  ASSERT_NE(slot, kNoSlot);
  EXPECT_EQ(allocations, 0u);
  const MapStats s = map->stats();
  EXPECT_EQ(s.eviction_passes, 1u);
  EXPECT_EQ(s.blocks_evicted, 4u);  // the farthest four evictable: 13, 12, 11, 10
  for (int i : {10, 11, 12, 13}) EXPECT_EQ(map->findBlock({i, 0, 0}), kNoSlot) << i;
  for (int i : {0, 7, 8, 9, 14, 15}) EXPECT_NE(map->findBlock({i, 0, 0}), kNoSlot) << i;
  EXPECT_EQ(s.blocks_in_use, 13u);
}

TEST(MapPool, NothingEvictableMeansRefusedAndCountedNeverACrash) {
  MappingConfig c = smallConfig(16);
  auto map = makeMap(c);
  const Eigen::Vector3f vehicle(0.0f, 0.0f, 0.0f);
  for (int i = 0; i < 16; ++i) ASSERT_NE(map->allocateBlock({i % 4, i / 4, 0}, vehicle), kNoSlot);
  map->beginFrame();
  EXPECT_EQ(map->allocateBlock({0, 0, 3}, vehicle), kNoSlot);
  EXPECT_EQ(map->allocateBlock({0, 0, 4}, vehicle), kNoSlot);
  const MapStats s = map->stats();
  EXPECT_EQ(s.blocks_refused, 2u);
  EXPECT_EQ(s.eviction_passes, 1u);  // one fruitless pass per frame, not one per request
  EXPECT_EQ(s.blocks_in_use, 16u);
  // Existing blocks are still found when the pool is full.
  EXPECT_NE(map->allocateBlock({1, 1, 0}, vehicle), kNoSlot);
}

TEST(MapPool, ReleasedBlockComesBackUnknown) {
  auto map = makeMap(smallConfig(4));
  const Eigen::Vector3f vehicle(0.0f, 0.0f, 0.0f);
  const std::uint32_t slot = map->allocateBlock({0, 0, 0}, vehicle);
  ASSERT_NE(slot, kNoSlot);
  map->tsdfBlock(slot)[0] = {0.0f, 5.0f};
  EXPECT_EQ(map->stateAt({0.05f, 0.05f, 0.05f}), VoxelState::kOccupied);
  map->releaseBlock(slot);
  EXPECT_EQ(map->stateAt({0.05f, 0.05f, 0.05f}), VoxelState::kUnknown);
  const std::uint32_t again = map->allocateBlock({0, 0, 0}, vehicle);
  ASSERT_NE(again, kNoSlot);
  EXPECT_EQ(map->stateAt({0.05f, 0.05f, 0.05f}), VoxelState::kUnknown);
}

// A hand-made map: a free corridor along +x at y = z = 0.05 with an occupied voxel at x = 2.05.
std::unique_ptr<SemanticTsdfMap> corridorMap() {
  auto map = makeMap(smallConfig(64));
  const Eigen::Vector3f vehicle(0.0f, 0.0f, 0.0f);
  for (int x = 0; x < 40; ++x) {
    const GridIndex v{x, 0, 0};
    const std::uint32_t slot = map->allocateBlock(map->blockOfVoxel(v), vehicle);
    TsdfVoxel& t = map->tsdfBlock(slot)[map->linearInBlock(v)];
    t = {x == 20 ? 0.0f : 0.3f, 1.0f};
    if (x == 20 || x == 21) {
      LabelVoxel& l = map->labelBlock(slot)[map->linearInBlock(v)];
      l = {7, 1, 0, 3, 4};
      map->header(slot).classes[0] |= 1u << 1;
    }
  }
  return map;
}

TEST(MapQueries, PointQueriesUseTheStateRule) {
  auto map = corridorMap();
  EXPECT_EQ(map->stateAt({0.55f, 0.05f, 0.05f}), VoxelState::kFree);
  EXPECT_EQ(map->stateAt({2.05f, 0.05f, 0.05f}), VoxelState::kOccupied);
  EXPECT_EQ(map->stateAt({2.05f, 0.95f, 0.05f}), VoxelState::kUnknown);  // allocated block, unset voxel
  EXPECT_EQ(map->stateAt({-5.0f, 0.05f, 0.05f}), VoxelState::kUnknown);  // no block
  EXPECT_FLOAT_EQ(map->distanceAt({0.55f, 0.05f, 0.05f}), 0.3f);
  EXPECT_TRUE(std::isnan(map->distanceAt({-5.0f, 0.05f, 0.05f})));
  const LabelVoxel l = map->labelAt({2.05f, 0.05f, 0.05f});
  EXPECT_EQ(l.instance, 7);
  EXPECT_EQ(l.class_id, 1);
  EXPECT_FLOAT_EQ(l.confidence(), 0.75f);
  EXPECT_EQ(map->labelAt({-5.0f, 0.0f, 0.0f}).observations, 0);
}

TEST(MapQueries, RayStopsAtTheFirstOccupiedVoxelWithoutAllocating) {
  auto map = corridorMap();
  int visited = 0;
  AllocationCounter heap;
  const RayResult r =
      map->castRay({0.05f, 0.05f, 0.05f}, {1.0f, 0.0f, 0.0f}, 10.0f, [&](const GridIndex&, const VoxelView&) {
        ++visited;
        return true;
      });
  const std::uint64_t allocations = heap.count();
  EXPECT_EQ(allocations, 0u);
  EXPECT_TRUE(r.hit_occupied);
  EXPECT_EQ(r.last_voxel, (GridIndex{20, 0, 0}));
  EXPECT_EQ(visited, 21);
  EXPECT_NEAR(r.last_range_m, 1.95f, 1e-4f);
  // Short ray: ends before the obstacle.
  const RayResult s = map->castRay({0.05f, 0.05f, 0.05f}, {1.0f, 0.0f, 0.0f}, 1.0f);
  EXPECT_FALSE(s.hit_occupied);
  EXPECT_EQ(s.last_voxel, (GridIndex{10, 0, 0}));
  // Visitor can stop early.
  const RayResult t = map->castRay({0.05f, 0.05f, 0.05f}, {1.0f, 0.0f, 0.0f}, 10.0f,
                                   [](const GridIndex& v, const VoxelView&) { return v.x < 5; });
  EXPECT_TRUE(t.stopped_by_visitor);
  EXPECT_EQ(t.last_voxel.x, 5);
}

TEST(MapQueries, RayTraversalVisitsEveryVoxelItCrosses) {
  auto map = makeMap(smallConfig(16));
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  for (int trial = 0; trial < 200; ++trial) {
    const Eigen::Vector3f o(u(rng), u(rng), u(rng));
    const Eigen::Vector3f d = Eigen::Vector3f(u(rng), u(rng), u(rng)).normalized();
    GridIndex prev = map->voxelIndexOf(o);
    float prev_t = 0.0f;
    bool first = true;
    int steps = 0;
    map->walkRay(o, d, 3.0f, [&](const GridIndex& v, float t) {
      if (!first) {
        // Face-connected steps only, and the previous voxel holds the ray's midpoint
        // between its entry and exit.
        const int manhattan = std::abs(v.x - prev.x) + std::abs(v.y - prev.y) + std::abs(v.z - prev.z);
        EXPECT_EQ(manhattan, 1);
        if (t - prev_t > 1e-4f) {
          EXPECT_EQ(map->voxelIndexOf(o + d * (0.5f * (t + prev_t))), prev);
        }
      }
      first = false;
      prev = v;
      prev_t = t;
      ++steps;
      return true;
    });
    EXPECT_EQ(prev, map->voxelIndexOf(o + d * 3.0f));
    EXPECT_GE(steps, 30);
  }
}

TEST(MapQueries, IterateVoxelsOfAClassAndCountStates) {
  auto map = corridorMap();
  int count = 0;
  map->forEachVoxelOfClass(1, 0.5f, [&](const GridIndex& v, const TsdfVoxel&, const LabelVoxel& l) {
    EXPECT_EQ(l.instance, 7);
    EXPECT_TRUE(v.x == 20 || v.x == 21);
    ++count;
  });
  EXPECT_EQ(count, 2);
  int none = 0;
  map->forEachVoxelOfClass(2, 0.0f, [&](const GridIndex&, const TsdfVoxel&, const LabelVoxel&) { ++none; });
  EXPECT_EQ(none, 0);
  const StateCounts all = map->countStates();
  EXPECT_EQ(all.occupied, 1u);
  EXPECT_EQ(all.free, 39u);
  EXPECT_EQ(all.unknown, 5u * 512u - 40u);
  const StateCounts roi = map->countStates(Aabb{{1.0f, 0.0f, 0.0f}, {2.5f, 0.1f, 0.1f}});
  EXPECT_EQ(roi.occupied, 1u);
  EXPECT_EQ(roi.free, 14u);  // x = 10..24 minus the occupied one
  EXPECT_EQ(roi.unknown, 0u);
}

}  // namespace
}  // namespace snbv::mapping
