#pragma once
/// A dense, one-byte-per-voxel snapshot of what the planner needs from both maps, over
/// the flight volume plus the ray length around it, rebuilt once per plan. Gains walk rays
/// through it instead of the block hash (no hash lookup, one byte per step, cache
/// friendly), and the free-space field is built from it. Per cell: the voxel state from
/// the map's one state rule, and whether its label class is the current target class or
/// another non-background class. Allocates once, at construction. Planner thread.
///
/// Layout: bricks of 4×4×4 cells, one 64-byte cache line each, bricks in x-fastest order;
/// a ray stays in one cache line for several steps whatever its direction, and a bitset
/// over the cells has exactly one 64-bit word per brick.

#include <cstddef>
#include <cstdint>
#include <vector>

#include <Eigen/Core>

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

  /// Copies state and class flags of every cell from `map` for target class `target`.
  /// O(cells), one hash lookup per block. Allocation-free.
  void rebuild(const mapping::SemanticTsdfMap& map, ClassId target) noexcept;

  [[nodiscard]] bool contains(const mapping::GridIndex& v) const noexcept {
    return v.x >= min_.x() && v.y >= min_.y() && v.z >= min_.z() && v.x < min_.x() + dims_.x() &&
           v.y < min_.y() + dims_.y() && v.z < min_.z() + dims_.z();
  }
  /// Cell index of volume-local coordinates (x, y, z ≥ 0, below dims()).
  [[nodiscard]] std::size_t localIndex(int x, int y, int z) const noexcept {
    const auto brick = (static_cast<std::size_t>(z >> 2) * bricks_y_ + static_cast<std::size_t>(y >> 2)) * bricks_x_ +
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
    return {min_.x() + bx * 4 + (local & 3), min_.y() + by * 4 + ((local >> 2) & 3), min_.z() + bz * 4 + (local >> 4)};
  }
  [[nodiscard]] std::uint8_t cell(std::size_t index) const noexcept { return cells_[index]; }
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
};

}  // namespace snbv::planning
