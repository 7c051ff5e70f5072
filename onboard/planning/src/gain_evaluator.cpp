#include "snbv/planning/gain_evaluator.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numbers>
#include <tuple>

namespace snbv::planning {

namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;

Eigen::Vector3f rotateYaw(const Eigen::Vector3f& d_B, float c, float s) noexcept {
  return {c * d_B.x() - s * d_B.y(), s * d_B.x() + c * d_B.y(), d_B.z()};
}

VoxelKey toKey(const mapping::GridIndex& g) noexcept { return {g.x, g.y, g.z}; }

SemanticCase caseOf(const mapping::VoxelView& view, ClassId target) noexcept {
  const bool unknown = view.state == mapping::VoxelState::kUnknown;
  const bool occupied = view.state == mapping::VoxelState::kOccupied;
  const ClassId cls = view.label != nullptr ? view.label->class_id : kBackgroundClass;
  return semanticCase(unknown, occupied, cls, target);
}

double distanceOf(const GainContext& ctx, const mapping::GridIndex& key) noexcept {
  return ctx.distance != nullptr ? ctx.distance->distance_m(toKey(key)) : std::numeric_limits<double>::infinity();
}

}  // namespace

double GainEvaluator::discountAt(const GainContext& ctx, std::size_t cell, const mapping::GridIndex& key,
                                 DiscountCost cost, double lambda, std::vector<double>& memo) const noexcept {
  if (ctx.distance == nullptr || ctx.distance->empty()) return 0.0;  // d = ∞
  // d² from the field at the cell's own index when it shares the volume's layout (the
  // planner's does), else by key.
  const float d2 = indexed_distance_ ? ctx.distance->distance2AtIndex(cell) : ctx.distance->distance2Voxels(toKey(key));
  // exp(−λ·c(d)) depends on d only, and d² is a whole number of voxel² in the field: memoise
  // it per d² (a pure function of d², so the table stays valid when L_tgt changes).
  const auto k = static_cast<std::size_t>(d2);
  if (d2 >= 0.0f && k < memo.size() && static_cast<float>(k) == d2) {
    if (std::isnan(memo[k])) memo[k] = discount(cost, lambda, ctx.distance->distance_m(toKey(key)));
    return memo[k];
  }
  return discount(cost, lambda, ctx.distance->distance_m(toKey(key)));
}

void GainEvaluator::resetDiscounts() noexcept {
  std::fill(discount_1_.begin(), discount_1_.end(), std::numeric_limits<double>::quiet_NaN());
  std::fill(discount_2_.begin(), discount_2_.end(), std::numeric_limits<double>::quiet_NaN());
}

RayGrid RayGrid::make(const CameraConfig& camera, const GainConfig& gain) {
  RayGrid g;
  g.max_range_m = static_cast<float>(camera.max_range_m);
  const double th = std::tan(0.5 * camera.depth_hfov_deg * kDegToRad);
  const double tv = std::tan(0.5 * camera.depth_vfov_deg * kDegToRad);
  const double rgb_th = std::tan(0.5 * camera.rgb_hfov_deg * kDegToRad);
  const double rgb_tv = std::tan(0.5 * camera.rgb_vfov_deg * kDegToRad);
  const int cols = gain.ray_columns;
  const int rows = gain.ray_rows;
  for (int r = 0; r < rows; ++r) {
    // Pixel-centre grid on the image plane at z = 1 (optical), i.e. tan-space.
    const double v = tv * (2.0 * (r + 0.5) / rows - 1.0);
    for (int c = 0; c < cols; ++c) {
      const double u = th * (2.0 * (c + 0.5) / cols - 1.0);
      // Optical (x right, y down, z forward) → body FLU: forward = z, left = −x, up = −y.
      const Eigen::Vector3d d(1.0, -u, -v);
      g.dirs_B.push_back(d.normalized().cast<float>());
      g.in_rgb.push_back(std::fabs(u) <= rgb_th && std::fabs(v) <= rgb_tv ? 1 : 0);
    }
  }
  return g;
}

GainEvaluator::GainEvaluator(const CameraConfig& camera, const GainConfig& gain, std::size_t volume_cells)
    : rays_(RayGrid::make(camera, gain)), gain_(gain) {
  seen_.assign((volume_cells + 63) / 64, 0u);
  seen_rgb_.assign((volume_cells + 63) / 64, 0u);
  target_hits_.reserve(rays_.dirs_B.size());
  // Each word is listed once, when it first turns non-zero: the word count bounds the lists.
  touched_.reserve(seen_.size());
  touched_rgb_.reserve(seen_rgb_.size());
  discount_1_.assign(1u << 17, std::numeric_limits<double>::quiet_NaN());
  discount_2_.assign(1u << 17, std::numeric_limits<double>::quiet_NaN());
}

template <bool kRgb, bool kChecked>
void GainEvaluator::walk(const GainContext& ctx, const Eigen::Vector3f& origin, const Eigen::Vector3f& dir,
                         const mapping::GridIndex& o, float range, NodeGain& out, std::uint64_t& visible,
                         std::uint64_t& visited) noexcept {
  // Amanatides–Woo on the dense snapshot: the same float arithmetic and tie-breaking as
  // SemanticTsdfMap::walkRay (so the same voxels as the reference), in volume-local
  // coordinates, with the cell index kept up to date per step (+1/+4/+16 inside a
  // brick, a brick stride when the step leaves it). FREE cells add nothing to any gain
  // (Visible counts UNKNOWN; eq. 5 is 0 for FREE), so they cost only the step; the
  // seen-bitsets are touched for UNKNOWN and OCCUPIED cells only. The ray stops after
  // the first OCCUPIED cell.
  const PlanningVolume& vol = *ctx.volume;
  const float voxel = vol.voxelSize();
  const Eigen::Vector3i lo = vol.minKey();
  const Eigen::Vector3i dims = vol.dims();
  const std::uint8_t* cells = vol.cellData();
  const mapping::RaySteps rs = mapping::RaySteps::start(origin, dir, o, voxel);
  const int* step = rs.step;
  const float* t_max = rs.t_max;
  const float* t_delta = rs.t_delta;
  // Index deltas: inside a brick the cell offset changes by 1, 4, 16 (x, y, z); leaving
  // it adds a brick (64, 64·bricks_x, 64·bricks_x·bricks_y) and wraps the in-brick offset.
  const auto bx = static_cast<std::ptrdiff_t>(dims.x() / 4);
  const auto by = static_cast<std::ptrdiff_t>(dims.y() / 4);
  const std::ptrdiff_t inner[3] = {1, 4, 16};
  const std::ptrdiff_t brick[3] = {64, 64 * bx, 64 * bx * by};
  std::ptrdiff_t d_in[3];
  std::ptrdiff_t d_cross[3];
  for (int a = 0; a < 3; ++a) {
    d_in[a] = step[a] * inner[a];
    d_cross[a] = step[a] * (brick[a] - 3 * inner[a]);
  }
  float tx = t_max[0], ty = t_max[1], tz = t_max[2];
  int x = o.x - lo.x(), y = o.y - lo.y(), z = o.z - lo.z();
  if constexpr (kChecked) {
    if (x < 0 || y < 0 || z < 0 || x >= dims.x() || y >= dims.y() || z >= dims.z()) return;
  }
  auto i = static_cast<std::ptrdiff_t>(vol.localIndex(x, y, z));
  // A step along axis a leaves the brick when the coordinate's low two bits wrap.
  const int edge[3] = {step[0] > 0 ? 3 : 0, step[1] > 0 ? 3 : 0, step[2] > 0 ? 3 : 0};
  const auto advance = [&](int& c, int a) {
    i += (c & 3) == edge[a] ? d_cross[a] : d_in[a];
    c += step[a];
  };
  // The explored space V in local coordinates (UNKNOWN outside it gains nothing).
  const int cx0 = ctx.count_min.x - lo.x(), cy0 = ctx.count_min.y - lo.y(), cz0 = ctx.count_min.z - lo.z();
  const int cx1 = ctx.count_max.x - lo.x(), cy1 = ctx.count_max.y - lo.y(), cz1 = ctx.count_max.z - lo.z();
  // The first RGB ray of this view to reach the cell (bit of word w) marks it: true.
  const auto firstRgb = [this](std::size_t w, std::uint64_t bit) noexcept {
    std::uint64_t& word = seen_rgb_[w];
    if ((word & bit) != 0) return false;
    if (word == 0) touched_rgb_.push_back(static_cast<std::uint32_t>(w));
    word |= bit;
    return true;
  };
  std::uint64_t n = 0;
  for (;;) {
    const auto ui = static_cast<std::size_t>(i);
    const std::uint8_t cell = cells[ui];
    ++n;
    const mapping::VoxelState state = PlanningVolume::stateOf(cell);
    if (state != mapping::VoxelState::kFree) {
      const std::uint64_t bit = std::uint64_t{1} << (ui & 63);
      const std::size_t w = ui >> 6;
      if (state == mapping::VoxelState::kUnknown) {
        const bool in_v = x >= cx0 && x <= cx1 && y >= cy0 && y <= cy1 && z >= cz0 && z <= cz1;
        if (in_v) {
          std::uint64_t& word = seen_[w];
          if ((word & bit) == 0) {
            if (word == 0) touched_.push_back(static_cast<std::uint32_t>(w));
            word |= bit;
            ++visible;
          }
          if constexpr (kRgb) {
            if (firstRgb(w, bit)) {
              out.semantic.unknown += discountAt(ctx, ui, {x + lo.x(), y + lo.y(), z + lo.z()}, gain_.c_1,
                                                 gain_.lambda_1, discount_1_);
            }
          }
        }
      } else {  // OCCUPIED: seen, and the ray ends here
        if constexpr (kRgb) {
          if ((cell & PlanningVolume::kTargetClass) != 0) {
            target_hits_.push_back(static_cast<std::uint32_t>(ui));  // N_rays: one per RGB ray ending here
          } else if ((cell & PlanningVolume::kOtherClass) != 0) {
            if (firstRgb(w, bit)) {
              out.semantic.surround += discountAt(ctx, ui, {x + lo.x(), y + lo.y(), z + lo.z()}, gain_.c_2,
                                                  gain_.lambda_2, discount_2_);
            }
          }
        }
        break;
      }
    }
    float t;
    if (ty < tx) {
      if (tz < ty) {
        t = tz; tz += t_delta[2]; advance(z, 2);
      } else {
        t = ty; ty += t_delta[1]; advance(y, 1);
      }
    } else if (tz < tx) {
      t = tz; tz += t_delta[2]; advance(z, 2);
    } else {
      t = tx; tx += t_delta[0]; advance(x, 0);
    }
    if (!(t <= range)) break;
    if constexpr (kChecked) {
      if (x < 0 || y < 0 || z < 0 || x >= dims.x() || y >= dims.y() || z >= dims.z()) break;
    }
  }
  visited += n;
}

NodeGain GainEvaluator::evaluate(const GainContext& ctx, const Viewpoint& vp) noexcept {
  NodeGain out;
  const PlanningVolume& vol = *ctx.volume;
  // Forget the previous view's marks: only the words it touched are non-zero.
  for (const std::uint32_t w : touched_) seen_[w] = 0;
  for (const std::uint32_t w : touched_rgb_) seen_rgb_[w] = 0;
  touched_.clear();
  touched_rgb_.clear();
  target_hits_.clear();
  indexed_distance_ = ctx.distance != nullptr && !ctx.distance->empty() &&
                      ctx.distance->indexedLike(vol.minKey(), vol.dims());
  const Eigen::Vector3f origin = vp.p_W.cast<float>();
  if (!origin.allFinite() || !std::isfinite(vp.yaw_rad)) return out;
  const auto c = static_cast<float>(std::cos(vp.yaw_rad));
  const auto s = static_cast<float>(std::sin(vp.yaw_rad));
  std::uint64_t visible = 0;
  std::uint64_t visited = 0;

  // The unchecked walk needs every voxel within the ray length (+1 voxel) of the origin
  // inside the snapshot; views outside the flight volume take the checked walk, which
  // stops where the snapshot ends.
  const mapping::GridIndex o = vol.voxelIndexOf(origin);
  const int reach = static_cast<int>(std::ceil(rays_.max_range_m / vol.voxelSize())) + 1;
  const bool unchecked = vol.contains({o.x - reach, o.y - reach, o.z - reach}) &&
                         vol.contains({o.x + reach, o.y + reach, o.z + reach});
  const float range = rays_.max_range_m;
  // Rays may start where the all-FREE space around the view ends (nothing to gain before).
  const float t0 = unchecked && ctx.skip_free_start ? vol.freeRadius(origin, 0.5f * range) : 0.0f;
  for (std::size_t r = 0; r < rays_.dirs_B.size(); ++r) {
    const bool rgb = ctx.semantic && rays_.in_rgb[r] != 0;
    const Eigen::Vector3f dir = rotateYaw(rays_.dirs_B[r], c, s);
    if (unchecked) {
      const Eigen::Vector3f start = t0 > 0.0f ? Eigen::Vector3f(origin + t0 * dir) : origin;
      const mapping::GridIndex so = t0 > 0.0f ? vol.voxelIndexOf(start) : o;
      rgb ? walk<true, false>(ctx, start, dir, so, range - t0, out, visible, visited)
          : walk<false, false>(ctx, start, dir, so, range - t0, out, visible, visited);
    } else {
      rgb ? walk<true, true>(ctx, origin, dir, o, range, out, visible, visited)
          : walk<false, true>(ctx, origin, dir, o, range, out, visible, visited);
    }
  }
  out.visible = static_cast<double>(visible);
  voxels_visited_ += visited;

  // S_refine: η_tgt·f(m) per target voxel, with N_rays(m) = RGB rays that ended in it.
  std::sort(target_hits_.begin(), target_hits_.end());
  for (std::size_t a = 0; a < target_hits_.size();) {
    std::size_t b = a;
    while (b < target_hits_.size() && target_hits_[b] == target_hits_[a]) ++b;
    const double weight = vol.targetWeight(target_hits_[a]);
    out.semantic.refine += gain_.eta_tgt * refineFactor(static_cast<double>(b - a), gain_.n_exp, weight);
    a = b;
  }
  return out;
}

NodeGain referenceGain(const mapping::SemanticTsdfMap& map, const GainContext& ctx, const RayGrid& rays,
                       const GainConfig& gain, const Viewpoint& vp) {
  struct Entry {
    mapping::VoxelView view;
    int rgb_rays = 0;
  };
  const auto less = [](const mapping::GridIndex& a, const mapping::GridIndex& b) {
    return std::tie(a.x, a.y, a.z) < std::tie(b.x, b.y, b.z);
  };
  std::map<mapping::GridIndex, Entry, decltype(less)> seen(less);
  const Eigen::Vector3f origin = vp.p_W.cast<float>();
  const auto c = static_cast<float>(std::cos(vp.yaw_rad));
  const auto s = static_cast<float>(std::sin(vp.yaw_rad));
  for (std::size_t r = 0; r < rays.dirs_B.size(); ++r) {
    const bool rgb = ctx.semantic && rays.in_rgb[r] != 0;
    map.castRay(origin, rotateYaw(rays.dirs_B[r], c, s), rays.max_range_m,
                     [&](const mapping::GridIndex& v, const mapping::VoxelView& view) {
                       Entry& e = seen[v];
                       e.view = view;
                       if (rgb) ++e.rgb_rays;
                       return true;
                     });
  }
  NodeGain out;
  for (const auto& [key, e] : seen) {
    const bool in_v = key.x >= ctx.count_min.x && key.x <= ctx.count_max.x && key.y >= ctx.count_min.y &&
                      key.y <= ctx.count_max.y && key.z >= ctx.count_min.z && key.z <= ctx.count_max.z;
    if (e.view.state == mapping::VoxelState::kUnknown && !in_v) continue;  // outside V: nothing
    if (e.view.state == mapping::VoxelState::kUnknown) out.visible += 1.0;
    if (e.rgb_rays == 0) continue;
    const SemanticCase kind = caseOf(e.view, ctx.target_class);
    const double d = kind == SemanticCase::kRefine ? 0.0 : distanceOf(ctx, key);
    const double weight = e.view.tsdf != nullptr ? e.view.tsdf->weight : 0.0;
    addSemanticGain(kind, d, e.rgb_rays, weight, gain, out.semantic);
  }
  return out;
}

}  // namespace snbv::planning
