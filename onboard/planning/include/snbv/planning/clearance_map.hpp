#pragma once
/// Where the vehicle may be: observed FREE space at least the vehicle radius away from
/// anything that is not observed FREE (OCCUPIED or UNKNOWN), inside the flight volume.
///
/// Distances are between voxel centres; a point is safe when no non-free voxel centre lies
/// within radius + half a voxel (the voxel's own half-extent) of its voxel's centre.
///
/// Evaluated lazily against this plan's PlanningVolume: the first query of a voxel scans
/// the ball of offsets within that distance (about 180 cells for 0.3 m at 0.1 m voxels,
/// stopping at the first non-free one) and the answer is kept for the rest of the plan.
/// A plan queries only the voxels its tree and trajectory pass through, a few thousand,
/// instead of transforming the whole flight volume (the dense distance transform this
/// replaces cost 15-30 ms per plan on the mission maps; the tests check both agree).
/// Planner thread only (the cache makes the const queries non-reentrant). Allocates
/// once at construction.

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "snbv/planning/config.hpp"
#include "snbv/planning/planning_volume.hpp"

namespace snbv::planning {

class ClearanceMap {
 public:
  /// clearance_m() is exact up to this distance and returns it beyond.
  static constexpr double kMaxClearance_m = 1.0;

  ClearanceMap(const BoundsConfig& bounds, double voxel_size_m, double vehicle_radius_m);

  /// Starts a plan on `volume` (kept by pointer until the next rebuild; it must cover the
  /// flight volume plus the radius, the planner's does). O(flight-volume cells / 4096)
  /// to forget the previous plan's answers. Allocation-free.
  /// UNKNOWN voxels within `body_clear_m` of `vehicle_W` count as free: the vehicle is
  /// there, so that space is physically empty even where the camera has not looked
  /// (behind it, at start-up). OCCUPIED voxels there still count.
  void rebuild(const PlanningVolume& volume, const Eigen::Vector3d& vehicle_W, double body_clear_m) noexcept;

  /// Inside the flight volume and safe. O(1) once the voxel was queried this plan,
  /// else O(ball) cell reads.
  [[nodiscard]] bool isSafe(const Eigen::Vector3d& p_W) const noexcept;
  /// Every point of the segment, sampled at half a voxel, is safe.
  [[nodiscard]] bool segmentSafe(const Eigen::Vector3d& a_W, const Eigen::Vector3d& b_W) const noexcept;
  /// Distance [m] from p's voxel centre to the nearest non-free voxel centre, exact up to
  /// kMaxClearance_m and that value beyond; 0 outside the box of the flight volume plus
  /// the radius. O(offsets up to the nearest non-free voxel), at most ~4200 cell reads.
  [[nodiscard]] double clearance_m(const Eigen::Vector3d& p_W) const noexcept;

 private:
  /// Not observed FREE, by the rule of rebuild() (outside the volume: UNKNOWN).
  [[nodiscard]] bool blocked(int x, int y, int z) const noexcept;
  [[nodiscard]] Eigen::Vector3i keyOf(const Eigen::Vector3d& p_W) const noexcept;
  [[nodiscard]] bool inBox(const Eigen::Vector3i& k) const noexcept {
    const Eigen::Vector3i l = k - box_min_;
    return (l.array() >= 0).all() && (l.array() < box_dims_.array()).all();
  }

  Eigen::Vector3d min_W_;
  Eigen::Vector3d max_W_;
  double voxel_size_m_;
  Eigen::Vector3i box_min_;  ///< voxel keys of the flight volume plus the radius
  Eigen::Vector3i box_dims_;
  std::vector<Eigen::Vector3i> ball_;   ///< offsets within radius + half a voxel
  std::vector<Eigen::Vector4i> rings_;  ///< offsets within kMaxClearance_m, (x, y, z, d²) by d²
  const PlanningVolume* volume_ = nullptr;
  Eigen::Vector3d body_;  ///< vehicle, in voxel-centre units
  double body2_ = 0.0;    ///< (body_clear_m / voxel)²
  /// Per box voxel, this plan's answer: 0 not asked yet, 1 safe, 2 not. Epoch-tagged in
  /// the upper bits so rebuild() need not clear it: a cell is current when its tag
  /// equals epoch_.
  mutable std::vector<std::uint8_t> answer_;
  std::uint8_t epoch_ = 0;
};

}  // namespace snbv::planning
