#pragma once
/// Exact Euclidean distance transform over a dense box of voxels (Felzenszwalb &
/// Huttenlocher 2012, separable lower envelopes): mark seed cells, transform, then read
/// the distance from any cell to the nearest seed, between voxel centres. O(cells) per
/// transform; storage allocated once for the box. Planner thread.

#include <cstddef>
#include <vector>

#include <Eigen/Core>

namespace snbv::planning {

class DenseDistanceField {
 public:
  /// Cells for voxel keys in [min_key, max_key] (inclusive).
  DenseDistanceField(const Eigen::Vector3i& min_key, const Eigen::Vector3i& max_key);

  /// Every cell infinitely far (no seeds).
  void reset() noexcept;
  /// Marks a seed; false (ignored) when `key` lies outside the box.
  bool markSeed(const Eigen::Vector3i& key) noexcept;
  /// Marks a seed by cell coordinates relative to min_key (caller checks the range).
  void markSeedLocal(int x, int y, int z) noexcept { dist2_[index(x, y, z)] = 0.0f; }
  /// Turns the marked seeds into squared distances. Allocation-free.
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
  [[nodiscard]] const Eigen::Vector3i& minKey() const noexcept { return min_key_; }
  [[nodiscard]] const Eigen::Vector3i& dims() const noexcept { return dims_; }
  [[nodiscard]] std::size_t cellCount() const noexcept { return dist2_.size(); }

 private:
  [[nodiscard]] std::size_t index(int x, int y, int z) const noexcept {
    return (static_cast<std::size_t>(z) * static_cast<std::size_t>(dims_.y()) + static_cast<std::size_t>(y)) *
               static_cast<std::size_t>(dims_.x()) +
           static_cast<std::size_t>(x);
  }
  void transform1d(std::size_t start, std::size_t stride, int n) noexcept;

  Eigen::Vector3i min_key_;
  Eigen::Vector3i dims_;
  std::vector<float> dist2_;
  std::vector<float> f_;
  std::vector<float> z_;
  std::vector<int> v_;
};

}  // namespace snbv::planning
