#pragma once
/// Exact Euclidean distance transform over a dense box of voxels (Felzenszwalb &
/// Huttenlocher 2012, separable lower envelopes): mark seed cells, transform, then read
/// the distance from any cell to the nearest seed, between voxel centres. O(cells) per
/// transform; storage allocated once for the box. Planner thread.

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace snbv::planning {

class DenseDistanceField {
 public:
  /// kLinear: x fastest, then y, then z. kBricks: PlanningVolume's layout (4×4×4 bricks,
  /// x-fastest inside and across bricks; dims rounded up to multiples of 4), so a field
  /// over the same box as a PlanningVolume is indexed by the volume's own cell index and
  /// a ray reads both from the same few cache lines.
  enum class Layout { kLinear, kBricks };

  /// Cells for voxel keys in [min_key, max_key] (inclusive).
  DenseDistanceField(const Eigen::Vector3i& min_key, const Eigen::Vector3i& max_key,
                     Layout layout = Layout::kLinear);

  /// Every cell infinitely far (no seeds).
  void reset() noexcept;
  /// Marks a seed; false (ignored) when `key` lies outside the box.
  bool markSeed(const Eigen::Vector3i& key) noexcept;
  /// Marks a seed by cell coordinates relative to min_key (caller checks the range).
  void markSeedLocal(int x, int y, int z) noexcept {
    dist2_[index(x, y, z)] = 0.0f;
    row_seeded_[static_cast<std::size_t>(z) * static_cast<std::size_t>(dims_.y()) +
                static_cast<std::size_t>(y)] = 1;
    slice_seeded_[static_cast<std::size_t>(z)] = 1;
  }
  /// Turns the marked seeds into squared distances (once per reset()). Allocation-free.
  /// The x pass (two sweeps, no envelope: every value is 0 or +∞ then) runs on
  /// the rows holding a seed only and the y pass on the z-slices holding one (elsewhere
  /// everything is still +∞ at that point), so its cost is one full pass plus the seeded
  /// part.
  void transform() noexcept;

  [[nodiscard]] bool contains(const Eigen::Vector3i& key) const noexcept {
    const Eigen::Vector3i l = key - min_key_;
    return (l.array() >= 0).all() && (l.array() < dims_.array()).all();
  }
  /// Squared distance in voxel units from `key` (inside the box) to the nearest seed;
  /// +∞ without seeds.
  [[nodiscard]] float distance2Voxels(const Eigen::Vector3i& key) const noexcept {
    const Eigen::Vector3i l = key - min_key_;
    return dist2_[index(l.x(), l.y(), l.z())];
  }
  /// Squared distance of the cell with index `i` (this field's layout).
  [[nodiscard]] float distance2AtIndex(std::size_t i) const noexcept { return dist2_[i]; }
  [[nodiscard]] Layout layout() const noexcept { return layout_; }
  [[nodiscard]] const Eigen::Vector3i& minKey() const noexcept { return min_key_; }
  [[nodiscard]] const Eigen::Vector3i& dims() const noexcept { return dims_; }
  [[nodiscard]] std::size_t cellCount() const noexcept { return dist2_.size(); }

 private:
  [[nodiscard]] std::size_t index(int x, int y, int z) const noexcept {
    if (layout_ == Layout::kBricks) {
      const auto brick =
          (static_cast<std::size_t>(z >> 2) * bricks_y_ + static_cast<std::size_t>(y >> 2)) * bricks_x_ +
          static_cast<std::size_t>(x >> 2);
      return (brick << 6) | static_cast<std::size_t>(((z & 3) << 4) | ((y & 3) << 2) | (x & 3));
    }
    return (static_cast<std::size_t>(z) * static_cast<std::size_t>(dims_.y()) + static_cast<std::size_t>(y)) *
               static_cast<std::size_t>(dims_.x()) +
           static_cast<std::size_t>(x);
  }
  /// One line of cells (axis 0/1/2 through local cell (x, y, z) with that coordinate 0).
  void transformLine(int axis, int x, int y, int z) noexcept;
  void transform1d(int n) noexcept;  ///< envelope of f_[0, n) in place

  Layout layout_;
  std::size_t bricks_x_ = 0;
  std::size_t bricks_y_ = 0;
  std::vector<std::uint8_t> row_seeded_;    ///< per x-row (y, z): holds a seed
  std::vector<std::uint8_t> slice_seeded_;  ///< per z-slice: holds a seed
  std::vector<std::size_t> line_;           ///< cell indices of the line being transformed
  std::vector<float> fv_;                   ///< f at the envelope's roots

  Eigen::Vector3i min_key_;
  Eigen::Vector3i dims_;
  std::vector<float> dist2_;
  std::vector<float> f_;
  std::vector<float> z_;
  std::vector<int> v_;
};

}  // namespace snbv::planning
