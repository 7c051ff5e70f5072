#include "snbv/mapping/mesh.hpp"

#include <bit>
#include <cmath>
#include <cstdio>
#include <cstring>

#include "marching_cubes_tables.hpp"
#include "snbv/common/colour.hpp"

namespace snbv::mapping {

static_assert(std::endian::native == std::endian::little, "PLY and snapshot writers assume little-endian");

std::array<std::uint8_t, 3> classColour(ClassId id) noexcept {
  if (id == kBackgroundClass) return {160, 160, 160};
  // Golden-ratio hue steps: neighbouring ids get distinct colours.
  return hsvToRgb(static_cast<double>(id) * 0.618034, 0.8, 0.95);
}

void appendBlockMesh(const SemanticTsdfMap& map, std::uint32_t slot, Mesh& mesh) {
  using detail::kMcEdgeTable;
  using detail::kMcTriTable;
  static constexpr int kCorner[8][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0},
                                        {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  static constexpr int kEdge[12][2] = {{0, 1}, {1, 2}, {2, 3}, {3, 0}, {4, 5}, {5, 6},
                                       {6, 7}, {7, 4}, {0, 4}, {1, 5}, {2, 6}, {3, 7}};
  const int n = map.blockVoxels();
  const float min_w = map.thresholds().min_weight;
  const GridIndex b = map.header(slot).index;
  const TsdfVoxel* block_tsdf = map.tsdfBlock(slot);
  const LabelVoxel* block_label = map.labelBlock(slot);
  for (int z = 0; z < n; ++z) {
    for (int y = 0; y < n; ++y) {
      for (int x = 0; x < n; ++x) {
        // Cubes inside the block read its arrays; those on its +x/+y/+z faces look up
        // the neighbouring blocks.
        const bool inside = x + 1 < n && y + 1 < n && z + 1 < n;
        const GridIndex v0{b.x * n + x, b.y * n + y, b.z * n + z};
        float d[8];
        const LabelVoxel* lab[8];
        bool complete = true;
        int cube = 0;
        for (int c = 0; c < 8 && complete; ++c) {
          VoxelView view;
          if (inside) {
            const int i = (x + kCorner[c][0]) + n * ((y + kCorner[c][1]) + n * (z + kCorner[c][2]));
            view.tsdf = block_tsdf + i;
            view.label = block_label + i;
          } else {
            view = map.voxel({v0.x + kCorner[c][0], v0.y + kCorner[c][1], v0.z + kCorner[c][2]});
          }
          if (view.tsdf == nullptr || !(view.tsdf->weight >= min_w)) {
            complete = false;
            break;
          }
          d[c] = view.tsdf->distance_m;
          lab[c] = view.label;
          if (d[c] < 0.0f) cube |= 1 << c;
        }
        if (!complete || kMcEdgeTable[cube] == 0) continue;
        Eigen::Vector3f on_edge[12];
        ClassId edge_class[12] = {};
        const Eigen::Vector3f origin = map.voxelCenter(v0);
        for (int e = 0; e < 12; ++e) {
          if ((kMcEdgeTable[cube] & (1 << e)) == 0) continue;
          const int a = kEdge[e][0], c = kEdge[e][1];
          const float denom = d[a] - d[c];
          const float t = std::abs(denom) > 1e-9f ? d[a] / denom : 0.5f;
          const Eigen::Vector3f pa(static_cast<float>(kCorner[a][0]), static_cast<float>(kCorner[a][1]),
                                   static_cast<float>(kCorner[a][2]));
          const Eigen::Vector3f pc(static_cast<float>(kCorner[c][0]), static_cast<float>(kCorner[c][1]),
                                   static_cast<float>(kCorner[c][2]));
          on_edge[e] = origin + map.voxelSize() * (pa + t * (pc - pa));
          edge_class[e] = (t < 0.5f ? lab[a] : lab[c])->class_id;
        }
        for (int i = 0; kMcTriTable[cube][i] != -1; i += 3) {
          for (int k = 0; k < 3; ++k) {
            const int e = kMcTriTable[cube][i + k];
            mesh.vertices_W.push_back(on_edge[e]);
            mesh.vertex_class.push_back(edge_class[e]);
            mesh.colours.push_back(classColour(edge_class[e]));
          }
        }
      }
    }
  }
}

Mesh extractMesh(const SemanticTsdfMap& map) {
  Mesh mesh;
  map.forEachBlock([&](std::uint32_t slot) { appendBlockMesh(map, slot, mesh); });
  return mesh;
}

void Mesh::clear() noexcept {
  vertices_W.clear();
  vertex_class.clear();
  colours.clear();
}

Status writePly(const Mesh& mesh, const char* path) noexcept {
  std::FILE* file = std::fopen(path, "wb");
  if (file == nullptr) return {StatusCode::kIoError, "mesh: cannot open the PLY file for writing"};
  const std::size_t nv = mesh.vertices_W.size();
  const std::size_t nf = nv / 3;
  bool ok =
      std::fprintf(file,
                   "ply\nformat binary_little_endian 1.0\ncomment snbv occupancy mesh, W frame, metres\n"
                   "element vertex %zu\nproperty float x\nproperty float y\nproperty float z\n"
                   "property uchar red\nproperty uchar green\nproperty uchar blue\n"
                   "element face %zu\nproperty list uchar int vertex_indices\nend_header\n",
                   nv, nf) > 0;
  for (std::size_t i = 0; ok && i < nv; ++i) {
    unsigned char rec[15];
    std::memcpy(rec, mesh.vertices_W[i].data(), 12);
    std::memcpy(rec + 12, mesh.colours[i].data(), 3);
    ok = std::fwrite(rec, sizeof rec, 1, file) == 1;
  }
  for (std::size_t f = 0; ok && f < nf; ++f) {
    unsigned char rec[13];
    rec[0] = 3;
    for (int k = 0; k < 3; ++k) {
      const auto index = static_cast<std::int32_t>(3 * f + static_cast<std::size_t>(k));
      std::memcpy(rec + 1 + 4 * k, &index, 4);
    }
    ok = std::fwrite(rec, sizeof rec, 1, file) == 1;
  }
  ok = (std::fclose(file) == 0) && ok;
  return ok ? Status::ok() : Status(StatusCode::kIoError, "mesh: writing the PLY file failed");
}

}  // namespace snbv::mapping
