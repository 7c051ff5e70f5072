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

/// A map of `pool_blocks` (0.1 m voxels, 8³ blocks) holding a first frame: a plane at
/// `z0_m` over nx × ny × nz blocks; and a mirror of `mirror_blocks`.
struct MapAndMirror {
  MapAndMirror(int pool_blocks, int mirror_blocks, int nx, int ny, int nz, float z0_m) {
    MappingConfig c;
    c.voxel_size_m = 0.1f;
    c.block_voxels = 8;
    c.pool_blocks = pool_blocks;
    auto m = mapping::SemanticTsdfMap::create(c);
    auto r = MeshMirror::create(c, mirror_blocks);
    if (m && r) {
      map = std::move(m).value();
      mirror = std::move(r).value();
      map->beginFrame();
      writePlane(*map, nx, ny, nz, z0_m, 1);
    }
  }
  std::unique_ptr<mapping::SemanticTsdfMap> map;
  std::unique_ptr<MeshMirror> mirror;
};

TEST(MeshMirror, MeshEqualsTheMapsAfterChangesAndEvictions) {
  MapAndMirror f(256, 64, 4, 3, 2, 0.75f);
  ASSERT_TRUE(f.map && f.mirror);
  mapping::SemanticTsdfMap& map = *f.map;
  MeshMirror& mirror = *f.mirror;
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
  MapAndMirror f(64, 8, 4, 3, 1, 0.35f);
  ASSERT_TRUE(f.map && f.mirror);
  int holds = 0;
  const mapping::Mesh mesh = mirrorMesh(*f.mirror, *f.map, 64, &holds);
  EXPECT_EQ(f.mirror->blocksInUse(), 8u);
  EXPECT_EQ(f.mirror->blocksTruncated(), 4u);
  EXPECT_GT(mesh.triangleCount(), 0u);
  EXPECT_LT(mesh.triangleCount(), mapping::extractMesh(*f.map).triangleCount());
}

}  // namespace
}  // namespace snbv
