#pragma once
/// A dense, one-byte-per-voxel snapshot of what the planner needs from both maps, over
/// the flight volume plus the ray length around it, rebuilt once per plan. Gains walk rays
/// through it instead of the block hash (no hash lookup, one byte per step, cache
/// friendly), and the free-space field is built from it. Per cell: the voxel state from
/// the map's one state rule, and whether its label class is the current target class or
/// another non-background class; for OCCUPIED cells of the target class also the TSDF
/// weight (f(m) of eq. 6 needs it), in a small sorted side table. With it the plan needs
/// nothing else from the map: the snapshot is what lets the service plan on its own
/// thread while the ingest thread integrates. Allocates once, at construction.
///
/// Layout: bricks of 4×4×4 cells, one 64-byte cache line each, bricks in x-fastest order;
/// a ray stays in one cache line for several steps whatever its direction, and a bitset
/// over the cells has exactly one 64-bit word per brick.

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "snbv/mapping/map.hpp"
#include "snbv/planning/config.hpp"

namespace snbv::planning {

class PlanningVolume {
 public:
  static constexpr std::uint8_t kStateMask = 0x3;  ///< mapping::VoxelState value
  static constexpr std::uint8_t kTargetClass = 0x4;
  static constexpr std::uint8_t kOtherClass = 0x8;

  /// Covers the flight volume grown by `margin_m` on every side.
  PlanningVolume(const BoundsConfig& bounds, double voxel_size_m, double margin_m);
  /// The cell count that constructor allocates (dims rounded up to whole bricks), as a
  /// double so that any configured volume can be checked before it is allocated.
  [[nodiscard]] static double cellCountFor(const BoundsConfig& bounds, double voxel_size_m,
                                           double margin_m) noexcept;

  /// Most OCCUPIED target-class cells whose weights are kept; beyond it they count as
  /// weight 0 (and targetWeightOverflow() says how many).
  static constexpr std::size_t kMaxTargetCells = 1u << 16;

  /// Copies state and class flags of every cell from `map` for target class `target`.
  /// O(cells), one hash lookup per block. Allocation-free.
  void rebuild(const mapping::SemanticTsdfMap& map, ClassId target) noexcept;

  /// TSDF weight of an OCCUPIED target-class cell (0 for any other cell). O(log n).
  [[nodiscard]] float targetWeight(std::size_t index) const noexcept;
  [[nodiscard]] std::size_t targetWeightOverflow() const noexcept { return target_overflow_; }

  [[nodiscard]] float voxelSize() const noexcept { return voxel_size_m_; }
  /// Global voxel index of a point (the map's own rule: floor(p / voxel size)).
  [[nodiscard]] mapping::GridIndex voxelIndexOf(const Eigen::Vector3f& p_W) const noexcept;

  [[nodiscard]] bool contains(const mapping::GridIndex& v) const noexcept {
    return v.x >= min_.x() && v.y >= min_.y() && v.z >= min_.z() && v.x < min_.x() + dims_.x() &&
           v.y < min_.y() + dims_.y() && v.z < min_.z() + dims_.z();
  }
  /// Cell index of volume-local coordinates (x, y, z ≥ 0, below dims()).
  [[nodiscard]] std::size_t localIndex(int x, int y, int z) const noexcept {
    const auto brick =
        (static_cast<std::size_t>(z >> 2) * bricks_y_ + static_cast<std::size_t>(y >> 2)) * bricks_x_ +
        static_cast<std::size_t>(x >> 2);
    return (brick << 6) | static_cast<std::size_t>(((z & 3) << 4) | ((y & 3) << 2) | (x & 3));
  }
  /// Precondition: contains(v).
  [[nodiscard]] std::size_t index(const mapping::GridIndex& v) const noexcept {
    return localIndex(v.x - min_.x(), v.y - min_.y(), v.z - min_.z());
  }
  /// Inverse of index().
  [[nodiscard]] mapping::GridIndex keyOf(std::size_t index) const noexcept {
    const std::size_t brick = index >> 6;
    const auto local = static_cast<int>(index & 63);
    const auto bx = static_cast<int>(brick % bricks_x_);
    const auto by = static_cast<int>((brick / bricks_x_) % bricks_y_);
    const auto bz = static_cast<int>(brick / (bricks_x_ * bricks_y_));
    return {min_.x() + bx * 4 + (local & 3), min_.y() + by * 4 + ((local >> 2) & 3),
            min_.z() + bz * 4 + (local >> 4)};
  }
  [[nodiscard]] std::uint8_t cell(std::size_t index) const noexcept { return cells_[index]; }
  [[nodiscard]] const std::uint8_t* cellData() const noexcept { return cells_.data(); }
  /// True when every cell of the brick holding local cell (x, y, z) is FREE (no gain can
  /// come from it). Local coordinates must lie inside dims().
  [[nodiscard]] bool brickFree(int x, int y, int z) const noexcept {
    return brick_free_[(static_cast<std::size_t>(z >> 2) * bricks_y_ + static_cast<std::size_t>(y >> 2)) *
                           bricks_x_ +
                       static_cast<std::size_t>(x >> 2)] != 0;
  }
  /// Radius [m] of the largest cube around `p_W`, among 0.4, 0.8, … `max_m`, whose cells are
  /// all FREE (whole bricks checked); 0 when there is none. O((r / 0.4 m)³) brick reads.
  [[nodiscard]] float freeRadius(const Eigen::Vector3f& p_W, float max_m) const noexcept;
  /// Distance [m] along the ray p_W + t·dir_W (unit direction) at which it enters the first
  /// brick that is not all FREE, walking whole bricks (a quarter of the voxel steps);
  /// +∞ when every brick it enters up to `range_m` is all FREE. Precondition: every
  /// voxel within `range_m` + 1 voxel of p_W lies inside the volume. The brick walk uses
  /// the same boundaries as the voxel walk, so the two agree up to float tie-breaking
  /// where a ray grazes a brick corner.
  [[nodiscard]] float freeRunEnd(const Eigen::Vector3f& p_W, const Eigen::Vector3f& dir_W,
                                 float range_m) const noexcept;
  [[nodiscard]] static mapping::VoxelState stateOf(std::uint8_t cell) noexcept {
    return static_cast<mapping::VoxelState>(cell & kStateMask);
  }
  [[nodiscard]] const Eigen::Vector3i& minKey() const noexcept { return min_; }
  [[nodiscard]] const Eigen::Vector3i& dims() const noexcept { return dims_; }
  [[nodiscard]] std::size_t cellCount() const noexcept { return cells_.size(); }

 private:
  Eigen::Vector3i min_;
  Eigen::Vector3i dims_;  ///< multiples of 4
  std::size_t bricks_x_ = 0;
  std::size_t bricks_y_ = 0;
  std::vector<std::uint8_t> cells_;
  std::vector<std::uint8_t> brick_free_;  ///< per brick: all 64 cells FREE
  float voxel_size_m_ = 0.0f;
  float inv_voxel_size_ = 0.0f;  ///< as the map computes it, so indices agree
  struct TargetWeight {
    std::uint32_t index;
    float weight;
  };
  std::vector<TargetWeight> target_weights_;  ///< sorted by index
  std::size_t target_overflow_ = 0;
};

}  // namespace snbv::planning
