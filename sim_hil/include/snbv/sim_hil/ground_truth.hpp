#pragma once
/// Ground-truth voxelisation of a scene for the metrics (privileged, harness only): each
/// voxel of a grid over the room is free, surface (a triangle of the scene passes through
/// it) or interior (inside a solid primitive), surface voxels carry the class and instance
/// of their object, and a bit per target says whether the voxel centre lies in that
/// target's region of interest.
///
/// Built at start-up (allocates the grid: 1 + 2 + 1 + 1 bytes per voxel); read-only after.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "snbv/common/status.hpp"
#include "snbv/sim_hil/scene.hpp"

namespace snbv::sim {

enum class VoxelTruth : std::uint8_t { kFree = 0, kSurface = 1, kInterior = 2 };

struct RoiVoxelCounts {
  std::size_t surface = 0;         ///< surface voxels in the ROI (what reconstruction can see)
  std::size_t target_surface = 0;  ///< of those, on the target object itself (V_tgt-k)
  std::size_t free = 0;
  std::size_t interior = 0;
};

struct GroundTruthVoxels {
  static constexpr std::size_t kMaxTargets = 8;  ///< bits of roi_bits

  double voxel_size_m = 0.0;
  Eigen::Vector3d origin_W = Eigen::Vector3d::Zero();  ///< min corner of voxel (0, 0, 0) [m]
  Eigen::Vector3i dims = Eigen::Vector3i::Zero();      ///< voxels along x, y, z
  std::vector<VoxelTruth> state;                       ///< x fastest, then y, then z
  std::vector<std::uint16_t> instance;                 ///< surface voxels: instance id (0: background)
  std::vector<ClassId> class_id;                       ///< surface voxels: class (kBackgroundClass elsewhere)
  std::vector<std::uint8_t> roi_bits;                  ///< bit k: centre inside ROI of target k
  std::vector<RoiVoxelCounts> roi;                     ///< per target
  std::size_t surface_count = 0, free_count = 0, interior_count = 0;

  [[nodiscard]] std::size_t index(int x, int y, int z) const noexcept {
    return static_cast<std::size_t>(x) +
           static_cast<std::size_t>(dims.x()) *
               (static_cast<std::size_t>(y) +
                static_cast<std::size_t>(dims.y()) * static_cast<std::size_t>(z));
  }
  [[nodiscard]] Eigen::Vector3d centre(int x, int y, int z) const noexcept {
    return origin_W + voxel_size_m * (Eigen::Vector3d(x, y, z) + Eigen::Vector3d::Constant(0.5));
  }
  /// Voxel holding p_W, or false when it lies outside the grid.
  [[nodiscard]] bool voxelOf(const Eigen::Vector3d& p_W, Eigen::Vector3i* v) const noexcept;
  /// Surface or interior (what blocks a ray); false outside the grid.
  [[nodiscard]] bool occupiedAt(const Eigen::Vector3i& v) const noexcept {
    return (v.array() >= 0).all() && (v.array() < dims.array()).all() &&
           state[index(v.x(), v.y(), v.z())] != VoxelTruth::kFree;
  }
};

/// Where a level camera can look from, for seeableVoxels.
struct SightConfig {
  Eigen::AlignedBox3d flight_W;  ///< positions the camera can take (e.g. flightBounds) [m, world]
  double max_range_m = 5.0;      ///< the depth camera's range [m]
  double vfov_deg = 58.0;        ///< the level camera's vertical field of view [deg]
  double clearance_m =
      0.0;             ///< a camera position is at least this far (per axis) from any occupied voxel [m]
  int azimuths = 36;   ///< ray directions around the vertical, evenly spaced
  int elevations = 7;  ///< ray elevations, evenly spaced across ±vfov/2 (≥ 2: both edges)
};

/// Which of `voxels` (grid indices, normally surface voxels) can be seen at all by a level
/// camera somewhere in the flight volume: a voxel is seeable when one of the fixed rays from
/// its centre (`azimuths` × `elevations` directions, elevations within ±vfov/2, so a level
/// camera at the ray's end holds the voxel inside its vertical field of view and can yaw to
/// face it) reaches, within max_range_m, a point inside flight_W with `clearance_m` to every
/// occupied voxel, before it meets an occupied (surface or interior) voxel. Occupied voxels
/// touching the start voxel (its 26 neighbours) do not block: where a surface passes near a
/// voxel boundary it is voxelised two voxels thick, and both are the one surface the camera
/// sees. Rays step half a voxel. Allocates one byte per grid voxel for the clearance;
/// O(voxels × directions × range / voxel size); harness start-up only, once per mission.
[[nodiscard]] std::vector<bool> seeableVoxels(const GroundTruthVoxels& g,
                                              std::span<const Eigen::Vector3i> voxels,
                                              const SightConfig& sight);

/// Voxelises `scene` over its room at `voxel_size_m` (any size > 0). Fails when the grid
/// would exceed `max_voxels`. Exact triangle/box overlap (separating axes) for surfaces,
/// exact inside tests for primitives (mesh objects have surfaces only). O(voxels + triangle
/// area / voxel²); start-up only.
[[nodiscard]] Result<GroundTruthVoxels, std::string> voxelise(const Scene& scene, double voxel_size_m,
                                                              std::size_t max_voxels = 400'000'000);

/// Separating-axis test: does the triangle (a, b, c) touch the axis-aligned box with
/// centre `centre` and half extents `half`? (Akenine-Möller 2001.)
[[nodiscard]] bool triangleBoxOverlap(const Eigen::Vector3d& centre, const Eigen::Vector3d& half,
                                      const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                      const Eigen::Vector3d& c) noexcept;

}  // namespace snbv::sim
