#pragma once
/// L_tgt: the listed voxels of the target instance being acquired (paper §3.3), and the
/// shortest distance d from any voxel to them, which eqs. 5's discounts use.
///
/// Voxels are named by their integer grid index (VoxelKey: global voxel coordinates,
/// voxel centre = (key + 0.5)·voxel_size). L_tgt holds OCCUPIED voxels of the target
/// class whose label confidence passed the threshold, kept as ONE 26-connected, compact
/// cluster: on first sight the largest connected component is taken; afterwards only
/// components touching the current list join, and nothing farther than
/// max_target_extent_m from the list's first centroid (its seed) is admitted. So a second
/// instance of the same class elsewhere in the room never merges into the one being
/// acquired. Capacity fixed at construction; overflow is counted.

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "snbv/planning/distance_field.hpp"

namespace snbv::planning {

using VoxelKey = Eigen::Vector3i;

struct TargetListStats {
  std::uint64_t updates = 0;
  std::uint64_t overflow = 0;           ///< candidates refused because the list was full
  std::uint64_t rejected_far = 0;       ///< candidates outside the compact extent
  std::uint64_t rejected_detached = 0;  ///< candidates in components not touching the list
};

class TargetList {
 public:
  /// Reserves room for `capacity` voxels (and as many candidates); the only allocations.
  TargetList(std::size_t capacity, double voxel_size_m, double max_extent_m);

  /// Maintains L_tgt from this plan's candidates (target class, OCCUPIED, confident).
  /// Returns the new size. Planner thread; allocation-free; O(n log n) in the candidates.
  std::size_t update(std::span<const VoxelKey> candidates) noexcept;
  void clear() noexcept;

  [[nodiscard]] std::size_t size() const noexcept { return voxels_.size(); }
  [[nodiscard]] bool empty() const noexcept { return voxels_.empty(); }
  [[nodiscard]] std::span<const VoxelKey> voxels() const noexcept { return voxels_; }
  /// Centroid of the seed component [m, W]; meaningful when !empty().
  [[nodiscard]] const Eigen::Vector3d& seed_W() const noexcept { return seed_W_; }
  [[nodiscard]] const TargetListStats& stats() const noexcept { return stats_; }

 private:
  [[nodiscard]] bool contains(const std::vector<VoxelKey>& sorted, const VoxelKey& k) const noexcept;

  std::size_t capacity_;
  double voxel_size_m_;
  double max_extent_m_;
  std::vector<VoxelKey> voxels_;          ///< L_tgt, sorted
  std::vector<VoxelKey> candidates_;      ///< scratch: sorted candidates
  std::vector<std::uint32_t> component_;  ///< scratch: component id per candidate
  std::vector<std::uint32_t> queue_;      ///< scratch: BFS queue
  std::vector<VoxelKey> merged_;          ///< scratch: next L_tgt
  Eigen::Vector3d seed_W_ = Eigen::Vector3d::Zero();
  TargetListStats stats_;
};

/// Exact Euclidean distance from voxel centres to the nearest L_tgt voxel centre, over a
/// fixed box of the grid (the mission bounds), by the separable distance transform of
/// Felzenszwalb & Huttenlocher (2012): O(cells) per rebuild. Queries outside the box (or
/// any query while a target lies outside it) fall back to a brute-force minimum over
/// L_tgt: exact, slower.
class TargetDistanceField {
 public:
  /// Box of voxel keys [min_key, max_key] (inclusive), for up to `max_targets` target
  /// voxels (L_tgt's capacity); allocates once.
  TargetDistanceField(const VoxelKey& min_key, const VoxelKey& max_key, double voxel_size_m,
                      std::size_t max_targets,
                      DenseDistanceField::Layout layout = DenseDistanceField::Layout::kLinear);

  /// Recomputes from `targets`. Planner thread, allocation-free.
  void rebuild(std::span<const VoxelKey> targets) noexcept;

  /// d [m] from the centre of voxel `key` to the nearest target voxel centre;
  /// +∞ when there are no targets.
  [[nodiscard]] double distance_m(const VoxelKey& key) const noexcept;
  /// d² in voxel² (a whole number) where the field answers exactly, else −1.
  [[nodiscard]] float distance2Voxels(const VoxelKey& key) const noexcept {
    return all_inside_ && !targets_.empty() && field_.contains(key) ? field_.distance2Voxels(key) : -1.0f;
  }
  [[nodiscard]] bool empty() const noexcept { return targets_.empty(); }
  /// True when the field is laid out in bricks over exactly this box (a PlanningVolume's
  /// minKey() and dims()) and answers exactly everywhere in it: then distance2AtIndex()
  /// takes the volume's cell index.
  [[nodiscard]] bool indexedLike(const Eigen::Vector3i& min_key, const Eigen::Vector3i& dims) const noexcept {
    return field_.layout() == DenseDistanceField::Layout::kBricks && all_inside_ &&
           field_.minKey() == min_key && field_.dims() == dims;
  }
  /// d² in voxel² of the cell with the volume index `i`; precondition indexedLike(…).
  [[nodiscard]] float distance2AtIndex(std::size_t i) const noexcept { return field_.distance2AtIndex(i); }
  /// Plain reference: brute-force minimum (for tests and for keys outside the box).
  [[nodiscard]] double bruteForceDistance_m(const VoxelKey& key) const noexcept;

 private:
  DenseDistanceField field_;
  double voxel_size_m_;
  std::span<const VoxelKey> targets_;
  bool all_inside_ = true;
  std::vector<VoxelKey> target_copy_;  ///< owned copy for the brute-force fallback
};

}  // namespace snbv::planning
