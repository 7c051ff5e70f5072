// The mesh built from MeshMirror's copy equals extractMesh() of the map itself, after
// the first pass, after blocks change (only those are copied again) and after a block
// is evicted; and the map lock hold is bounded by the blocks copied per sync() call.
#include "snbv/service/mesh_mirror.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "snbv/mapping/map.hpp"
#include "snbv/mapping/mesh.hpp"

namespace snbv {
namespace {

/// Writes a tilted plane z = z0 + 0.1·x (signed distances, full weight) into every
/// voxel of blocks [0, nx) × [0, ny) × [0, nz), with class `cls`.
void writePlane(mapping::SemanticTsdfMap& map, int nx, int ny, int nz, float z0_m, ClassId cls) {
  const int n = map.blockVoxels();
  for (int bz = 0; bz < nz; ++bz) {
    for (int by = 0; by < ny; ++by) {
      for (int bx = 0; bx < nx; ++bx) {
        const mapping::GridIndex b{bx, by, bz};
        const std::uint32_t slot = map.allocateBlock(b, Eigen::Vector3f::Zero());
        ASSERT_NE(slot, mapping::kNoSlot);
        mapping::TsdfVoxel* t = map.tsdfBlock(slot);
        mapping::LabelVoxel* l = map.labelBlock(slot);
        for (int i = 0; i < map.voxelsPerBlock(); ++i) {
          const mapping::GridIndex v{bx * n + i % n, by * n + (i / n) % n, bz * n + i / (n * n)};
          const Eigen::Vector3f p = map.voxelCenter(v);
          t[i].distance_m = (z0_m + 0.1f * p.x()) - p.z();
          t[i].weight = 1.0f;
          l[i].class_id = cls;
          l[i].observations = 1;
          l[i].label_count = 1;
        }
        map.header(slot).last_update_frame = map.frameCounter();
      }
    }
  }
}

void expectSameMesh(const mapping::Mesh& a, const mapping::Mesh& b) {
  ASSERT_EQ(a.vertices_W.size(), b.vertices_W.size());
  ASSERT_GT(a.vertices_W.size(), 0u);
  // Both walk the blocks in slot order (the copy allocates in the map's order here).
  for (std::size_t i = 0; i < a.vertices_W.size(); ++i) {
    ASSERT_EQ(a.vertices_W[i], b.vertices_W[i]) << i;
    ASSERT_EQ(a.vertex_class[i], b.vertex_class[i]) << i;
  }
}

mapping::Mesh mirrorMesh(MeshMirror& mirror, const mapping::SemanticTsdfMap& map, int per_hold, int* holds) {
  *holds = 1;
  while (!mirror.sync(map, per_hold)) ++*holds;
  while (!mirror.build(3)) {
  }
  return mirror.mesh();
}

TEST(MeshMirror, MeshEqualsTheMapsAfterChangesAndEvictions) {
  MappingConfig c;
  c.voxel_size_m = 0.1f;
  c.block_voxels = 8;
  c.pool_blocks = 256;
  auto map_r = mapping::SemanticTsdfMap::create(c);
  ASSERT_TRUE(map_r);
  mapping::SemanticTsdfMap& map = *map_r.value();
  map.beginFrame();
  writePlane(map, 4, 3, 2, 0.75f, 1);
  auto mirror_r = MeshMirror::create(c, 64);
  ASSERT_TRUE(mirror_r);
  MeshMirror& mirror = *mirror_r.value();

  int holds = 0;
  expectSameMesh(mirrorMesh(mirror, map, 5, &holds), mapping::extractMesh(map));
  EXPECT_EQ(holds, 24 / 5 + 1);  // 24 blocks, at most 5 copies per hold
  EXPECT_EQ(mirror.blocksInUse(), 24u);

  // Nothing changed: the next pass copies nothing, so one call completes it.
  expectSameMesh(mirrorMesh(mirror, map, 5, &holds), mapping::extractMesh(map));
  EXPECT_EQ(holds, 1);

  // A new frame moves the plane in 3 blocks; another class there.
  map.beginFrame();
  writePlane(map, 1, 3, 1, 0.55f, 62);
  expectSameMesh(mirrorMesh(mirror, map, 5, &holds), mapping::extractMesh(map));
  EXPECT_EQ(holds, 1);  // 3 changed blocks fit in one hold

  // Evicted blocks leave the copy too.
  map.releaseBlock(map.findBlock({3, 2, 1}));
  map.releaseBlock(map.findBlock({0, 0, 0}));
  expectSameMesh(mirrorMesh(mirror, map, 5, &holds), mapping::extractMesh(map));
  EXPECT_EQ(mirror.blocksInUse(), 22u);
  EXPECT_EQ(mirror.blocksTruncated(), 0u);
}

TEST(MeshMirror, AFullCopyLeavesBlocksOutAndCountsThem) {
  MappingConfig c;
  c.pool_blocks = 64;
  auto map_r = mapping::SemanticTsdfMap::create(c);
  ASSERT_TRUE(map_r);
  mapping::SemanticTsdfMap& map = *map_r.value();
  map.beginFrame();
  writePlane(map, 4, 3, 1, 0.35f, 1);
  auto mirror_r = MeshMirror::create(c, 8);
  ASSERT_TRUE(mirror_r);
  MeshMirror& mirror = *mirror_r.value();
  int holds = 0;
  const mapping::Mesh mesh = mirrorMesh(mirror, map, 64, &holds);
  EXPECT_EQ(mirror.blocksInUse(), 8u);
  EXPECT_EQ(mirror.blocksTruncated(), 4u);
  EXPECT_GT(mesh.triangleCount(), 0u);
  EXPECT_LT(mesh.triangleCount(), mapping::extractMesh(map).triangleCount());
}

}  // namespace
}  // namespace snbv
