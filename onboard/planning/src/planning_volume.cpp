#include "snbv/planning/planning_volume.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace snbv::planning {

PlanningVolume::PlanningVolume(const BoundsConfig& bounds, double voxel_size_m, double margin_m)
    : voxel_size_m_(static_cast<float>(voxel_size_m)),
      inv_voxel_size_(static_cast<float>(1.0 / voxel_size_m)) {
  target_weights_.reserve(kMaxTargetCells);
  for (int a = 0; a < 3; ++a) {
    const auto i = static_cast<std::size_t>(a);
    const int lo = static_cast<int>(std::floor((bounds.min_m[i] - margin_m) / voxel_size_m));
    const int hi = static_cast<int>(std::floor((bounds.max_m[i] + margin_m) / voxel_size_m));
    min_[a] = lo;
    dims_[a] = (hi - lo + 1 + 3) / 4 * 4;  // whole bricks
  }
  bricks_x_ = static_cast<std::size_t>(dims_.x() / 4);
  bricks_y_ = static_cast<std::size_t>(dims_.y() / 4);
  cells_.assign(static_cast<std::size_t>(dims_.x()) * static_cast<std::size_t>(dims_.y()) *
                    static_cast<std::size_t>(dims_.z()),
                std::uint8_t{0});
  brick_free_.assign(cells_.size() / 64, std::uint8_t{0});
}

double PlanningVolume::cellCountFor(const BoundsConfig& bounds, double voxel_size_m,
                                    double margin_m) noexcept {
  double cells = 1.0;
  for (std::size_t i = 0; i < 3; ++i) {
    const double lo = std::floor((bounds.min_m[i] - margin_m) / voxel_size_m);
    const double hi = std::floor((bounds.max_m[i] + margin_m) / voxel_size_m);
    cells *= std::ceil((hi - lo + 1.0) / 4.0) * 4.0;  // whole bricks, as the constructor
  }
  return cells;
}

void PlanningVolume::rebuild(const mapping::SemanticTsdfMap& map, ClassId target) noexcept {
  static_assert(static_cast<int>(mapping::VoxelState::kUnknown) == 0);
  std::memset(cells_.data(), 0, cells_.size());  // UNKNOWN, background
  target_weights_.clear();
  target_overflow_ = 0;
  const int n = map.blockVoxels();
  const mapping::GridIndex b_lo = map.blockOfVoxel({min_.x(), min_.y(), min_.z()});
  const mapping::GridIndex b_hi =
      map.blockOfVoxel({min_.x() + dims_.x() - 1, min_.y() + dims_.y() - 1, min_.z() + dims_.z() - 1});
  for (int bz = b_lo.z; bz <= b_hi.z; ++bz) {
    for (int by = b_lo.y; by <= b_hi.y; ++by) {
      for (int bx = b_lo.x; bx <= b_hi.x; ++bx) {
        const std::uint32_t slot = map.findBlock({bx, by, bz});
        if (slot == mapping::kNoSlot) continue;  // never observed: stays UNKNOWN
        const mapping::TsdfVoxel* tsdf = map.tsdfBlock(slot);
        const mapping::LabelVoxel* labels = map.labelBlock(slot);
        // Clip the block to the volume.
        const int x0 = std::max(0, min_.x() - bx * n), x1 = std::min(n, min_.x() + dims_.x() - bx * n);
        const int y0 = std::max(0, min_.y() - by * n), y1 = std::min(n, min_.y() + dims_.y() - by * n);
        const int z0 = std::max(0, min_.z() - bz * n), z1 = std::min(n, min_.z() + dims_.z() - bz * n);
        for (int z = z0; z < z1; ++z) {
          for (int y = y0; y < y1; ++y) {
            for (int x = x0; x < x1; ++x) {
              const int i = x + n * (y + n * z);
              const mapping::VoxelState state = map.stateOf(tsdf[i]);
              auto c = static_cast<std::uint8_t>(state);
              const ClassId cls = labels[i].class_id;
              const std::size_t cell =
                  localIndex(bx * n + x - min_.x(), by * n + y - min_.y(), bz * n + z - min_.z());
              if (cls == target) {
                c |= kTargetClass;
                if (state == mapping::VoxelState::kOccupied) {
                  if (target_weights_.size() < target_weights_.capacity()) {
                    target_weights_.push_back({static_cast<std::uint32_t>(cell), tsdf[i].weight});
                  } else {
                    ++target_overflow_;
                  }
                }
              } else if (cls != kBackgroundClass) {
                c |= kOtherClass;
              }
              cells_[cell] = c;
            }
          }
        }
      }
    }
  }
  std::sort(target_weights_.begin(), target_weights_.end(),
            [](const TargetWeight& a, const TargetWeight& b) { return a.index < b.index; });
  // A brick is all FREE when each of its 64 bytes is exactly FREE with no class flag.
  static_assert(static_cast<std::uint8_t>(mapping::VoxelState::kFree) != 0);
  constexpr std::uint8_t kFreeCell = static_cast<std::uint8_t>(mapping::VoxelState::kFree);
  for (std::size_t b = 0; b < brick_free_.size(); ++b) {
    const std::uint8_t* c = cells_.data() + (b << 6);
    std::uint8_t all = 1;
    for (int k = 0; k < 64; ++k) all &= static_cast<std::uint8_t>((c[k] & kStateMask) == kFreeCell);
    brick_free_[b] = all;
  }
}

float PlanningVolume::freeRadius(const Eigen::Vector3f& p_W, float max_m) const noexcept {
  const mapping::GridIndex o = voxelIndexOf(p_W);
  float best = 0.0f;
  for (float r = 0.4f; r <= max_m + 1e-6f; r += 0.4f) {
    // Cells within r (+1 voxel for the voxel a ray crosses on its way out) of p.
    const int k = static_cast<int>(std::ceil(r / voxel_size_m_)) + 1;
    const int x0 = o.x - k - min_.x(), x1 = o.x + k - min_.x();
    const int y0 = o.y - k - min_.y(), y1 = o.y + k - min_.y();
    const int z0 = o.z - k - min_.z(), z1 = o.z + k - min_.z();
    if (x0 < 0 || y0 < 0 || z0 < 0 || x1 >= dims_.x() || y1 >= dims_.y() || z1 >= dims_.z()) break;
    bool free = true;
    for (int z = z0 & ~3; free && z <= z1; z += 4)
      for (int y = y0 & ~3; free && y <= y1; y += 4)
        for (int x = x0 & ~3; free && x <= x1; x += 4) free = brickFree(x, y, z);
    if (!free) break;
    best = r;
  }
  return best;
}

float PlanningVolume::freeRunEnd(const Eigen::Vector3f& p_W, const Eigen::Vector3f& dir_W,
                                 float range_m) const noexcept {
  // Amanatides–Woo over bricks (4 voxels a side) in volume-local coordinates; the brick
  // of the start is the one of its voxel (the map's floor rule), so both walks start in
  // the same cell.
  const mapping::GridIndex o = voxelIndexOf(p_W);
  const int b[3] = {(o.x - min_.x()) >> 2, (o.y - min_.y()) >> 2, (o.z - min_.z()) >> 2};
  const float brick_m = 4.0f * voxel_size_m_;
  const std::ptrdiff_t stride[3] = {1, static_cast<std::ptrdiff_t>(bricks_x_),
                                    static_cast<std::ptrdiff_t>(bricks_x_ * bricks_y_)};
  float t_max[3];
  float t_delta[3];
  std::ptrdiff_t d_index[3];
  for (int a = 0; a < 3; ++a) {
    // Brick boundaries in world coordinates: (min + 4·b)·voxel.
    const float lo_m = static_cast<float>(min_[a] + 4 * b[a]) * voxel_size_m_;
    const float d = dir_W[a];
    if (d > 0.0f) {
      t_max[a] = (lo_m + brick_m - p_W[a]) / d;
      t_delta[a] = brick_m / d;
      d_index[a] = stride[a];
    } else if (d < 0.0f) {
      t_max[a] = (lo_m - p_W[a]) / d;
      t_delta[a] = -brick_m / d;
      d_index[a] = -stride[a];
    } else {
      t_max[a] = INFINITY;
      t_delta[a] = INFINITY;
      d_index[a] = 0;
    }
  }
  auto i = (static_cast<std::ptrdiff_t>(b[2]) * stride[2]) + (static_cast<std::ptrdiff_t>(b[1]) * stride[1]) +
           b[0];
  float t = 0.0f;
  const std::uint8_t* free = brick_free_.data();
  for (;;) {
    if (free[static_cast<std::size_t>(i)] == 0) return t;
    const int a = t_max[0] < t_max[1] ? (t_max[0] < t_max[2] ? 0 : 2) : (t_max[1] < t_max[2] ? 1 : 2);
    t = t_max[a];
    if (!(t <= range_m)) return INFINITY;
    t_max[a] += t_delta[a];
    i += d_index[a];
  }
}

float PlanningVolume::targetWeight(std::size_t index) const noexcept {
  const auto it = std::lower_bound(target_weights_.begin(), target_weights_.end(), index,
                                   [](const TargetWeight& w, std::size_t i) { return w.index < i; });
  return it != target_weights_.end() && it->index == index ? it->weight : 0.0f;
}

mapping::GridIndex PlanningVolume::voxelIndexOf(const Eigen::Vector3f& p_W) const noexcept {
  // The map's rule (SemanticTsdfMap::voxelIndexOf), so views index the same voxels.
  return {static_cast<int>(std::floor(p_W.x() * inv_voxel_size_)),
          static_cast<int>(std::floor(p_W.y() * inv_voxel_size_)),
          static_cast<int>(std::floor(p_W.z() * inv_voxel_size_))};
}

}  // namespace snbv::planning
