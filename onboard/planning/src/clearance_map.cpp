#include "snbv/planning/clearance_map.hpp"

#include <algorithm>
#include <cmath>

namespace snbv::planning {

namespace {

Eigen::Vector3i floorKey(const Eigen::Vector3d& p, double v) {
  return {static_cast<int>(std::floor(p.x() / v)), static_cast<int>(std::floor(p.y() / v)),
          static_cast<int>(std::floor(p.z() / v))};
}

// answer_ bytes: low two bits the answer, the upper six the plan's epoch (1..63).
constexpr std::uint8_t kSafe = 1;
constexpr std::uint8_t kUnsafe = 2;
constexpr int kEpochShift = 2;
constexpr std::uint8_t kEpochs = 63;

}  // namespace

ClearanceMap::ClearanceMap(const BoundsConfig& bounds, double voxel_size_m, double vehicle_radius_m)
    : min_W_(bounds.min_m[0], bounds.min_m[1], bounds.min_m[2]),
      max_W_(bounds.max_m[0], bounds.max_m[1], bounds.max_m[2]),
      voxel_size_m_(voxel_size_m) {
  // The box covers the flight volume plus the clearance around it, so obstacles just
  // outside the volume still count.
  const int pad = static_cast<int>(std::ceil(vehicle_radius_m / voxel_size_m)) + 1;
  box_min_ = floorKey(min_W_, voxel_size_m) - Eigen::Vector3i::Constant(pad);
  box_dims_ =
      floorKey(max_W_, voxel_size_m) + Eigen::Vector3i::Constant(pad) - box_min_ + Eigen::Vector3i::Ones();
  answer_.assign(static_cast<std::size_t>(box_dims_.x()) * static_cast<std::size_t>(box_dims_.y()) *
                     static_cast<std::size_t>(box_dims_.z()),
                 std::uint8_t{0});
  const double threshold2 = std::pow(vehicle_radius_m / voxel_size_m + 0.5, 2.0);  // voxel²
  const int r = static_cast<int>(std::floor(std::sqrt(threshold2)));
  for (int z = -r; z <= r; ++z)
    for (int y = -r; y <= r; ++y)
      for (int x = -r; x <= r; ++x)
        if (x * x + y * y + z * z <= threshold2) ball_.emplace_back(x, y, z);
  // Nearest first: a blocked voxel is usually close to the query when there is one.
  std::sort(ball_.begin(), ball_.end(), [](const Eigen::Vector3i& a, const Eigen::Vector3i& b) {
    return a.squaredNorm() < b.squaredNorm();
  });
  const int c = static_cast<int>(std::ceil(kMaxClearance_m / voxel_size_m));
  for (int z = -c; z <= c; ++z)
    for (int y = -c; y <= c; ++y)
      for (int x = -c; x <= c; ++x)
        if (x * x + y * y + z * z <= c * c) rings_.emplace_back(x, y, z, x * x + y * y + z * z);
  std::stable_sort(rings_.begin(), rings_.end(),
                   [](const Eigen::Vector4i& a, const Eigen::Vector4i& b) { return a.w() < b.w(); });
}

void ClearanceMap::rebuild(const PlanningVolume& volume, const Eigen::Vector3d& vehicle_W,
                           double body_clear_m) noexcept {
  volume_ = &volume;
  body_ = vehicle_W / voxel_size_m_ - Eigen::Vector3d::Constant(0.5);  // voxel-centre units
  body2_ = std::pow(body_clear_m / voxel_size_m_, 2.0);
  // A new epoch makes every kept answer stale; the cache is cleared once per 63 plans.
  if (++epoch_ > kEpochs) {
    std::fill(answer_.begin(), answer_.end(), std::uint8_t{0});
    epoch_ = 1;
  }
}

bool ClearanceMap::blocked(int x, int y, int z) const noexcept {
  const mapping::GridIndex v{x, y, z};
  const mapping::VoxelState state = volume_->contains(v)
                                        ? PlanningVolume::stateOf(volume_->cell(volume_->index(v)))
                                        : mapping::VoxelState::kUnknown;
  if (state == mapping::VoxelState::kFree) return false;
  if (state == mapping::VoxelState::kUnknown) {
    return (Eigen::Vector3d(x, y, z) - body_).squaredNorm() > body2_;
  }
  return true;  // OCCUPIED
}

Eigen::Vector3i ClearanceMap::keyOf(const Eigen::Vector3d& p_W) const noexcept {
  return floorKey(p_W, voxel_size_m_);
}

bool ClearanceMap::isSafe(const Eigen::Vector3d& p_W) const noexcept {
  if (volume_ == nullptr || !p_W.allFinite() || (p_W.array() < min_W_.array()).any() ||
      (p_W.array() > max_W_.array()).any())
    return false;
  const Eigen::Vector3i k = keyOf(p_W);
  if (!inBox(k)) return false;
  const Eigen::Vector3i l = k - box_min_;
  std::uint8_t& a = answer_[(static_cast<std::size_t>(l.z()) * static_cast<std::size_t>(box_dims_.y()) +
                             static_cast<std::size_t>(l.y())) *
                                static_cast<std::size_t>(box_dims_.x()) +
                            static_cast<std::size_t>(l.x())];
  if ((a >> kEpochShift) != epoch_) {
    bool safe = true;
    for (const Eigen::Vector3i& o : ball_) {
      if (blocked(k.x() + o.x(), k.y() + o.y(), k.z() + o.z())) {
        safe = false;
        break;
      }
    }
    a = static_cast<std::uint8_t>((epoch_ << kEpochShift) | (safe ? kSafe : kUnsafe));
  }
  return (a & 3) == kSafe;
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
  if (volume_ == nullptr || !p_W.allFinite()) return 0.0;
  const Eigen::Vector3i k = keyOf(p_W);
  if (!inBox(k)) return 0.0;
  for (const Eigen::Vector4i& o : rings_) {
    if (blocked(k.x() + o.x(), k.y() + o.y(), k.z() + o.z())) {
      return std::sqrt(static_cast<double>(o.w())) * voxel_size_m_;
    }
  }
  return kMaxClearance_m;
}

}  // namespace snbv::planning
