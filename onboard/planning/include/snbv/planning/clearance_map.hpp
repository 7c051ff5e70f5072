#pragma once
/// Where the vehicle may be: observed FREE space at least the vehicle radius away from
/// anything that is not observed FREE (OCCUPIED or UNKNOWN), inside the flight volume.
/// Rebuilt once per plan from the occupancy layer as a dense distance field over the
/// flight volume, so that every point and segment check of the tree and the trajectory
/// is O(1) per sample instead of a sphere of map lookups.
///
/// Distances are between voxel centres; a point is safe when the nearest non-free voxel
/// centre is farther than radius + half a voxel (the voxel's own half-extent).
/// Planner thread. Allocates once at construction.

#include <Eigen/Core>

#include "snbv/mapping/map.hpp"
#include "snbv/planning/config.hpp"
#include "snbv/planning/distance_field.hpp"
#include "snbv/planning/planning_volume.hpp"

namespace snbv::planning {

class ClearanceMap {
 public:
  ClearanceMap(const BoundsConfig& bounds, double voxel_size_m, double vehicle_radius_m);

  /// Re-reads this plan's volume snapshot over the flight volume. O(cells). Allocation-free.
  /// UNKNOWN voxels within `body_clear_m` of `vehicle_W` count as free: the vehicle is
  /// there, so that space is physically empty even where the camera has not looked
  /// (behind it, at start-up). OCCUPIED voxels there still count.
  /// `volume` must cover the flight volume plus the radius (the planner's does).
  void rebuild(const PlanningVolume& volume, const Eigen::Vector3d& vehicle_W, double body_clear_m) noexcept;

  [[nodiscard]] bool isSafe(const Eigen::Vector3d& p_W) const noexcept;
  /// Every point of the segment, sampled at half a voxel, is safe.
  [[nodiscard]] bool segmentSafe(const Eigen::Vector3d& a_W, const Eigen::Vector3d& b_W) const noexcept;
  /// Distance [m] from p to the nearest non-free voxel centre (0 outside the volume).
  [[nodiscard]] double clearance_m(const Eigen::Vector3d& p_W) const noexcept;

 private:
  [[nodiscard]] Eigen::Vector3i keyOf(const Eigen::Vector3d& p_W) const noexcept;

  Eigen::Vector3d min_W_;
  Eigen::Vector3d max_W_;
  double voxel_size_m_;
  double threshold2_voxels_;  ///< (radius + half voxel)² in voxel units
  DenseDistanceField field_;
};

}  // namespace snbv::planning
