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

void ClearanceMap::rebuild(const PlanningVolume& volume, const Eigen::Vector3d& vehicle_W,
                           double body_clear_m) noexcept {
  field_.reset();
  const Eigen::Vector3i lo = field_.minKey();
  const Eigen::Vector3i dims = field_.dims();
  const Eigen::Vector3d body = vehicle_W / voxel_size_m_ - Eigen::Vector3d::Constant(0.5);  // voxel-centre units
  const double body2 = std::pow(body_clear_m / voxel_size_m_, 2.0);
  for (int z = 0; z < dims.z(); ++z) {
    for (int y = 0; y < dims.y(); ++y) {
      for (int x = 0; x < dims.x(); ++x) {
        const mapping::GridIndex v{lo.x() + x, lo.y() + y, lo.z() + z};
        const mapping::VoxelState state = volume.contains(v) ? PlanningVolume::stateOf(volume.cell(volume.index(v)))
                                                             : mapping::VoxelState::kUnknown;
        bool free = state == mapping::VoxelState::kFree;
        if (state == mapping::VoxelState::kUnknown) {
          free = (Eigen::Vector3d(v.x, v.y, v.z) - body).squaredNorm() <= body2;
        }
        if (!free) field_.markSeedLocal(x, y, z);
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
