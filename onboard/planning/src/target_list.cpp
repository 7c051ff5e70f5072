#include "snbv/planning/target_list.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace snbv::planning {

namespace {

bool keyLess(const VoxelKey& a, const VoxelKey& b) noexcept {
  if (a.x() != b.x()) return a.x() < b.x();
  if (a.y() != b.y()) return a.y() < b.y();
  return a.z() < b.z();
}

constexpr std::uint32_t kUnvisited = std::numeric_limits<std::uint32_t>::max();

}  // namespace

TargetList::TargetList(std::size_t capacity, double voxel_size_m, double max_extent_m)
    : capacity_(capacity), voxel_size_m_(voxel_size_m), max_extent_m_(max_extent_m) {
  voxels_.reserve(capacity);
  candidates_.reserve(capacity);
  component_.reserve(capacity);
  queue_.reserve(capacity);
  merged_.reserve(capacity);
}

bool TargetList::contains(const std::vector<VoxelKey>& sorted, const VoxelKey& k) const noexcept {
  return std::binary_search(sorted.begin(), sorted.end(), k, keyLess);
}

void TargetList::clear() noexcept {
  voxels_.clear();
  seed_W_.setZero();
}

std::size_t TargetList::update(std::span<const VoxelKey> candidates) noexcept {
  ++stats_.updates;
  candidates_.clear();
  for (const VoxelKey& k : candidates) {
    if (candidates_.size() == capacity_) {
      stats_.overflow += candidates.size() - capacity_;
      break;
    }
    candidates_.push_back(k);
  }
  std::sort(candidates_.begin(), candidates_.end(), keyLess);
  candidates_.erase(std::unique(candidates_.begin(), candidates_.end()), candidates_.end());

  // 26-connected components of the candidates (BFS over sorted keys).
  const std::size_t n = candidates_.size();
  component_.assign(n, kUnvisited);
  std::uint32_t components = 0;
  std::uint32_t largest = kUnvisited;
  std::size_t largest_size = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (component_[i] != kUnvisited) continue;
    const std::uint32_t id = components++;
    queue_.clear();
    queue_.push_back(static_cast<std::uint32_t>(i));
    component_[i] = id;
    for (std::size_t head = 0; head < queue_.size(); ++head) {
      const VoxelKey c = candidates_[queue_[head]];
      for (int dz = -1; dz <= 1; ++dz) {
        for (int dy = -1; dy <= 1; ++dy) {
          for (int dx = -1; dx <= 1; ++dx) {
            const VoxelKey nb = c + VoxelKey(dx, dy, dz);
            const auto it = std::lower_bound(candidates_.begin(), candidates_.end(), nb, keyLess);
            if (it == candidates_.end() || *it != nb) continue;
            const auto j = static_cast<std::size_t>(it - candidates_.begin());
            if (component_[j] != kUnvisited) continue;
            component_[j] = id;
            queue_.push_back(static_cast<std::uint32_t>(j));
          }
        }
      }
    }
    if (queue_.size() > largest_size) {
      largest_size = queue_.size();
      largest = id;
    }
  }
  if (n == 0) return voxels_.size();

  // Which components join: on first sight the largest; afterwards those that overlap or
  // touch the current list.
  const bool first = voxels_.empty();
  merged_.clear();
  if (first) {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    std::size_t count = 0;
    for (std::size_t i = 0; i < n; ++i) {
      if (component_[i] != largest) continue;
      sum += (candidates_[i].cast<double>().array() + 0.5).matrix();
      ++count;
    }
    seed_W_ = sum / static_cast<double>(count) * voxel_size_m_;
  }
  // component → joins? Reuse queue_ as a per-component flag array.
  queue_.assign(components, 0u);
  if (first) {
    queue_[largest] = 1u;
  } else {
    for (std::size_t i = 0; i < n; ++i) {
      if (queue_[component_[i]] != 0u) continue;
      const VoxelKey c = candidates_[i];
      bool touches = false;
      for (int dz = -1; dz <= 1 && !touches; ++dz) {
        for (int dy = -1; dy <= 1 && !touches; ++dy) {
          for (int dx = -1; dx <= 1 && !touches; ++dx) {
            touches = contains(voxels_, c + VoxelKey(dx, dy, dz));
          }
        }
      }
      if (touches) queue_[component_[i]] = 1u;
    }
  }

  // Previous members stay (a voxel whose label confidence dipped is not forgotten),
  // joined components are added, within the compact extent and the capacity.
  for (const VoxelKey& k : voxels_) merged_.push_back(k);
  for (std::size_t i = 0; i < n; ++i) {
    if (queue_[component_[i]] == 0u) {
      ++stats_.rejected_detached;
      continue;
    }
    const Eigen::Vector3d centre = (candidates_[i].cast<double>().array() + 0.5).matrix() * voxel_size_m_;
    if ((centre - seed_W_).norm() > max_extent_m_) {
      ++stats_.rejected_far;
      continue;
    }
    if (contains(voxels_, candidates_[i])) continue;
    if (merged_.size() == capacity_) {
      ++stats_.overflow;
      continue;
    }
    merged_.push_back(candidates_[i]);
  }
  std::sort(merged_.begin(), merged_.end(), keyLess);
  voxels_.swap(merged_);
  return voxels_.size();
}

TargetDistanceField::TargetDistanceField(const VoxelKey& min_key, const VoxelKey& max_key,
                                         double voxel_size_m, std::size_t max_targets,
                                         DenseDistanceField::Layout layout)
    : field_(min_key, max_key, layout), voxel_size_m_(voxel_size_m) {
  target_copy_.reserve(max_targets);
}

void TargetDistanceField::rebuild(std::span<const VoxelKey> targets) noexcept {
  field_.reset();
  target_copy_.clear();
  all_inside_ = true;
  for (const VoxelKey& t : targets) {
    if (target_copy_.size() == target_copy_.capacity()) break;  // caller's list is bounded the same
    target_copy_.push_back(t);
    // A target outside the box would be missed by the field: answer every query exactly.
    if (!field_.markSeed(t)) all_inside_ = false;
  }
  targets_ = target_copy_;
  field_.transform();
}

double TargetDistanceField::bruteForceDistance_m(const VoxelKey& key) const noexcept {
  long best = std::numeric_limits<long>::max();
  for (const VoxelKey& t : targets_) {
    const Eigen::Vector3i d = key - t;
    const long d2 = static_cast<long>(d.x()) * d.x() + static_cast<long>(d.y()) * d.y() +
                    static_cast<long>(d.z()) * d.z();
    best = std::min(best, d2);
  }
  if (best == std::numeric_limits<long>::max()) return std::numeric_limits<double>::infinity();
  return std::sqrt(static_cast<double>(best)) * voxel_size_m_;
}

double TargetDistanceField::distance_m(const VoxelKey& key) const noexcept {
  if (targets_.empty()) return std::numeric_limits<double>::infinity();
  if (!all_inside_ || !field_.contains(key)) return bruteForceDistance_m(key);
  return std::sqrt(static_cast<double>(field_.distance2Voxels(key))) * voxel_size_m_;
}

}  // namespace snbv::planning
