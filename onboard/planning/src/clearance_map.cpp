#include "snbv/planning/clearance_map.hpp"

#include <cmath>

namespace snbv::planning {

namespace {
Eigen::Vector3i floorKey(const Eigen::Vector3d& p, double v) {
  return {static_cast<int>(std::floor(p.x() / v)), static_cast<int>(std::floor(p.y() / v)),
          static_cast<int>(std::floor(p.z() / v))};
}
}  // namespace

ClearanceMap::ClearanceMap(const BoundsConfig& bounds, double voxel_size_m, double vehicle_radius_m)
    : min_W_(bounds.min_m[0], bounds.min_m[1], bounds.min_m[2]),
      max_W_(bounds.max_m[0], bounds.max_m[1], bounds.max_m[2]),
      voxel_size_m_(voxel_size_m),
      threshold2_voxels_(std::pow(vehicle_radius_m / voxel_size_m + 0.5, 2.0)),
      // The field covers the flight volume plus the clearance around it, so obstacles just
      // outside the volume still count.
      field_(floorKey(min_W_, voxel_size_m) - Eigen::Vector3i::Constant(static_cast<int>(std::ceil(vehicle_radius_m / voxel_size_m)) + 1),
             floorKey(max_W_, voxel_size_m) + Eigen::Vector3i::Constant(static_cast<int>(std::ceil(vehicle_radius_m / voxel_size_m)) + 1)) {}

void ClearanceMap::rebuild(const mapping::SemanticTsdfMap& map) noexcept {
  field_.reset();
  const Eigen::Vector3i lo = field_.minKey();
  const Eigen::Vector3i dims = field_.dims();
  const int n = map.blockVoxels();
  // Walk the box block by block: one hash lookup per block, then its voxels.
  const mapping::GridIndex b_lo = map.blockOfVoxel({lo.x(), lo.y(), lo.z()});
  const mapping::GridIndex b_hi = map.blockOfVoxel({lo.x() + dims.x() - 1, lo.y() + dims.y() - 1, lo.z() + dims.z() - 1});
  for (int bz = b_lo.z; bz <= b_hi.z; ++bz) {
    for (int by = b_lo.y; by <= b_hi.y; ++by) {
      for (int bx = b_lo.x; bx <= b_hi.x; ++bx) {
        const std::uint32_t slot = map.findBlock({bx, by, bz});
        const mapping::TsdfVoxel* voxels = slot == mapping::kNoSlot ? nullptr : map.tsdfBlock(slot);
        for (int z = 0; z < n; ++z) {
          const int kz = bz * n + z - lo.z();
          if (kz < 0 || kz >= dims.z()) continue;
          for (int y = 0; y < n; ++y) {
            const int ky = by * n + y - lo.y();
            if (ky < 0 || ky >= dims.y()) continue;
            for (int x = 0; x < n; ++x) {
              const int kx = bx * n + x - lo.x();
              if (kx < 0 || kx >= dims.x()) continue;
              const bool free = voxels != nullptr &&
                                map.stateOf(voxels[x + n * (y + n * z)]) == mapping::VoxelState::kFree;
              if (!free) field_.markSeedLocal(kx, ky, kz);
            }
          }
        }
      }
    }
  }
  field_.transform();
}

Eigen::Vector3i ClearanceMap::keyOf(const Eigen::Vector3d& p_W) const noexcept { return floorKey(p_W, voxel_size_m_); }

bool ClearanceMap::isSafe(const Eigen::Vector3d& p_W) const noexcept {
  if (!p_W.allFinite() || (p_W.array() < min_W_.array()).any() || (p_W.array() > max_W_.array()).any()) return false;
  const Eigen::Vector3i k = keyOf(p_W);
  return field_.contains(k) && field_.distance2Voxels(k) > threshold2_voxels_;
}

bool ClearanceMap::segmentSafe(const Eigen::Vector3d& a_W, const Eigen::Vector3d& b_W) const noexcept {
  const double len = (b_W - a_W).norm();
  const auto steps = static_cast<int>(std::ceil(len / (0.5 * voxel_size_m_)));
  for (int i = 0; i <= steps; ++i) {
    const double f = steps > 0 ? static_cast<double>(i) / steps : 0.0;
    if (!isSafe(a_W + f * (b_W - a_W))) return false;
  }
  return true;
}

double ClearanceMap::clearance_m(const Eigen::Vector3d& p_W) const noexcept {
  const Eigen::Vector3i k = keyOf(p_W);
  if (!field_.contains(k)) return 0.0;
  return std::sqrt(static_cast<double>(field_.distance2Voxels(k))) * voxel_size_m_;
}

}  // namespace snbv::planning
