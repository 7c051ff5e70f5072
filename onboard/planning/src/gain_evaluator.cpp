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

VoxelKey toKey(const mapping::GridIndex& g) noexcept {
  return {g.x, g.y, g.z};
}

SemanticCase caseOf(const mapping::VoxelView& view, ClassId target) noexcept {
  const bool unknown = view.state == mapping::VoxelState::kUnknown;
  const bool occupied = view.state == mapping::VoxelState::kOccupied;
  const ClassId cls = view.label != nullptr ? view.label->class_id : kBackgroundClass;
  return semanticCase(unknown, occupied, cls, target);
}

double distanceOf(const GainContext& ctx, const mapping::GridIndex& key) noexcept {
  return ctx.distance != nullptr ? ctx.distance->distance_m(toKey(key))
                                 : std::numeric_limits<double>::infinity();
}

}  // namespace

// exp(−λ·c(d)) depends on d only, and d² is a whole number of voxel² in the field: memoise
// it per d² (a pure function of d², so the table stays valid when L_tgt changes). The
// memo hit is inline on the ray walk's path; the rest is out of line.
[[gnu::always_inline]] inline double GainEvaluator::discountAt(const GainContext& ctx, std::size_t cell,
                                                               const mapping::GridIndex& key,
                                                               DiscountCost cost, double lambda,
                                                               std::vector<double>& memo) const noexcept {
  if (indexed_distance_) {
    const float d2 = ctx.distance->distance2AtIndex(cell);
    const auto k = static_cast<std::size_t>(d2);
    if (d2 >= 0.0f && k < memo.size() && static_cast<float>(k) == d2 && !std::isnan(memo[k])) return memo[k];
  }
  return discountMiss(ctx, cell, key, cost, lambda, memo);
}

double GainEvaluator::discountMiss(const GainContext& ctx, std::size_t cell, const mapping::GridIndex& key,
                                   DiscountCost cost, double lambda,
                                   std::vector<double>& memo) const noexcept {
  if (ctx.distance == nullptr || ctx.distance->empty()) return 0.0;  // d = ∞
  // d² from the field at the cell's own index when it shares the volume's layout (the
  // planner's does), else by key.
  const float d2 =
      indexed_distance_ ? ctx.distance->distance2AtIndex(cell) : ctx.distance->distance2Voxels(toKey(key));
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
      g.ray_weight.push_back(static_cast<float>(std::pow(1.0 + u * u + v * v, -1.5)));
    }
  }
  return g;
}

PanoramaGrid PanoramaGrid::make(const CameraConfig& camera, const YawConfig& yaw) {
  PanoramaGrid g;
  g.rays.max_range_m = static_cast<float>(camera.max_range_m);
  g.columns = std::max(1, static_cast<int>(std::lround(360.0 / yaw.step_deg)));
  g.step_rad = 2.0 * std::numbers::pi / g.columns;
  g.rows = yaw.rows;
  const double tv = std::tan(0.5 * camera.depth_vfov_deg * kDegToRad);
  const double rgb_tv = std::tan(0.5 * camera.rgb_vfov_deg * kDegToRad);
  g.rgb_row_begin = g.rows;
  g.rgb_row_end = 0;
  for (int r = 0; r < g.rows; ++r) {
    const double v = tv * (2.0 * (r + 0.5) / g.rows - 1.0);
    if (std::fabs(v) <= rgb_tv) {
      g.rgb_row_begin = std::min(g.rgb_row_begin, r);
      g.rgb_row_end = r + 1;
    }
  }
  if (g.rgb_row_end <= g.rgb_row_begin) g.rgb_row_begin = g.rgb_row_end = g.rows / 2;
  for (int c = 0; c < g.columns; ++c) {
    const double az = c * g.step_rad;
    for (int r = 0; r < g.rows; ++r) {
      const double v = tv * (2.0 * (r + 0.5) / g.rows - 1.0);
      // The pinhole row at u = 0 (the body frame's forward = optical z, up = −optical y),
      // turned by the column's azimuth.
      const Eigen::Vector3d d(std::cos(az), std::sin(az), -v);
      g.rays.dirs_B.push_back(d.normalized().cast<float>());
      g.rays.in_rgb.push_back(r >= g.rgb_row_begin && r < g.rgb_row_end ? 1 : 0);
      // Solid angle cos(el)·d(az)·d(el) = (1 + v²)^(−3/2)·d(az)·dv, relative to a ray of
      // the same spacing at the centre; GainEvaluator scales it to the exact grid's.
      g.rays.ray_weight.push_back(static_cast<float>(std::pow(1.0 + v * v, -1.5)));
    }
  }
  return g;
}

GainEvaluator::GainEvaluator(const CameraConfig& camera, const GainConfig& gain, std::size_t volume_cells,
                             const YawConfig& yaw)
    : rays_(RayGrid::make(camera, gain)),
      panorama_(PanoramaGrid::make(camera, yaw)),
      gain_(gain),
      depth_hfov_rad_(camera.depth_hfov_deg * kDegToRad),
      rgb_hfov_rad_(camera.rgb_hfov_deg * kDegToRad) {
  // The exact grid spaces its columns depth_hfov / ray_columns apart (at the centre) and
  // its rows over the same height as the panorama's.
  refine_ray_scale_ = (panorama_.step_rad / (depth_hfov_rad_ / gain.ray_columns)) *
                      (static_cast<double>(gain.ray_rows) / panorama_.rows);
  column_score_.assign(static_cast<std::size_t>(panorama_.columns), 0.0);
  heading_score_.assign(static_cast<std::size_t>(panorama_.columns), 0.0);
  near_best_ = yaw.near_best;
  face_target_ = yaw.face_target;
  column_hits_end_.assign(static_cast<std::size_t>(panorama_.columns), 0u);
  column_hits_.reserve(panorama_.rays.dirs_B.size());
  // The panorama's ray weights in units of the exact grid's central ray.
  for (float& w : panorama_.rays.ray_weight) w *= static_cast<float>(refine_ray_scale_);
  const std::size_t most_hits = std::max(rays_.dirs_B.size(), panorama_.rays.dirs_B.size());
  target_hits_.reserve(most_hits);
  target_hit_weight_.reserve(most_hits);
  hit_order_.reserve(most_hits);
  seen_.assign((volume_cells + 63) / 64, 0u);
  seen_rgb_.assign((volume_cells + 63) / 64, 0u);
  // Each word is listed once, when it first turns non-zero: the word count bounds the lists.
  touched_.reserve(seen_.size());
  touched_rgb_.reserve(seen_rgb_.size());
  discount_1_.assign(1u << 17, std::numeric_limits<double>::quiet_NaN());
  discount_2_.assign(1u << 17, std::numeric_limits<double>::quiet_NaN());
}

// One ray's Amanatides–Woo state on the dense snapshot, in volume-local coordinates, with
// the cell index kept up to date per step (+1/+4/+16 inside a brick, a brick stride when
// the step leaves it). The same float arithmetic and tie-breaking as
// SemanticTsdfMap::walkRay, so the same voxels as the reference.
struct GainEvaluator::Ray {
  float t_max[3];
  float t_delta[3];
  float range;
  int c[3];  ///< local voxel coordinates
  int step[3];
  const std::ptrdiff_t* d_index[3];  ///< Walk::d_index for the axis and its direction
  std::ptrdiff_t i;                  ///< cell index
  bool rgb;
};

// What the rays of one view share: the view, the snapshot's layout and the running sums.
struct GainEvaluator::Walk {
  const GainContext& ctx;
  const PlanningVolume& vol;
  const RayGrid* grid = nullptr;  ///< the rays walked
  Eigen::Vector3f origin = Eigen::Vector3f::Zero();
  mapping::GridIndex o{};
  float cos_yaw = 1.0f, sin_yaw = 0.0f;
  float range = 0.0f;
  bool unchecked = false;
  bool skip = false;
  std::size_t next = 0;                    ///< next ray of the grid to start
  std::size_t end = 0;                     ///< one past the last ray to start
  int count_lo[3] = {}, count_hi[3] = {};  ///< V in local coordinates
  bool all_in_v = false;                   ///< V holds the whole snapshot
  /// Index change of a step along axis a, in direction s (0: −, 1: +), from a cell with
  /// c[a] & 3 = k: inside the brick ±1, ±4, ±16; out of it a brick stride less the
  /// in-brick wrap. A table, not a branch: which step leaves the brick follows no
  /// pattern a predictor learns.
  std::ptrdiff_t d_index[3][2][4] = {};
  float t_free = 0.0f;  ///< every cell within this distance of the origin is FREE
  NodeGain out{};
  std::uint64_t visible = 0;
  std::uint64_t visited = 0;
};

// Starts the next ray of the grid that has anything to walk; false when none is left.
// With the free-start skip a brick walk finds the first brick along the ray that is not
// all FREE (nothing to gain before it) and the voxel walk starts a hundredth of a voxel
// before it, inside the last free brick; a ray whose bricks are all FREE is dropped.
bool GainEvaluator::startRay(Walk& w, Ray& ray) noexcept {
  const PlanningVolume& vol = w.vol;
  const Eigen::Vector3i lo = vol.minKey();
  const Eigen::Vector3i dims = vol.dims();
  while (w.next < w.end) {
    const std::size_t r = w.next++;
    const Eigen::Vector3f dir = rotateYaw(w.grid->dirs_B[r], w.cos_yaw, w.sin_yaw);
    float t0 = 0.0f;
    if (w.skip) {
      const float t_run = w.t_free > 0.0f
                              ? vol.freeRunEnd(w.origin + w.t_free * dir, dir, w.range - w.t_free) + w.t_free
                              : vol.freeRunEnd(w.origin, dir, w.range);
      if (!(t_run <= w.range)) continue;  // all FREE to the end of the ray
      t0 = std::max(0.0f, t_run - 0.01f * vol.voxelSize());
    }
    const Eigen::Vector3f start = t0 > 0.0f ? Eigen::Vector3f(w.origin + t0 * dir) : w.origin;
    const mapping::GridIndex so = t0 > 0.0f ? vol.voxelIndexOf(start) : w.o;
    ray.c[0] = so.x - lo.x();
    ray.c[1] = so.y - lo.y();
    ray.c[2] = so.z - lo.z();
    if (!w.unchecked && (ray.c[0] < 0 || ray.c[1] < 0 || ray.c[2] < 0 || ray.c[0] >= dims.x() ||
                         ray.c[1] >= dims.y() || ray.c[2] >= dims.z())) {
      continue;  // a view outside the snapshot sees nothing
    }
    const mapping::RaySteps rs = mapping::RaySteps::start(start, dir, so, vol.voxelSize());
    for (int a = 0; a < 3; ++a) {
      ray.t_max[a] = rs.t_max[a];
      ray.t_delta[a] = rs.t_delta[a];
      ray.step[a] = rs.step[a];
      ray.d_index[a] = w.d_index[a][rs.step[a] > 0 ? 1 : 0];
    }
    ray.range = w.range - t0;
    ray.i = static_cast<std::ptrdiff_t>(vol.localIndex(ray.c[0], ray.c[1], ray.c[2]));
    ray.rgb = w.ctx.semantic && w.grid->in_rgb[r] != 0;
    ray_weight_ = w.grid->ray_weight[r];
    return true;
  }
  return false;
}

// The bookkeeping of a cell that is not FREE (FREE cells add nothing to any gain:
// Visible counts UNKNOWN, eq. 5 is 0 for FREE), at local coordinates c. The seen-bitsets
// dedupe per view; an OCCUPIED cell is seen and ends the ray (false).
[[gnu::always_inline]] inline bool GainEvaluator::visitCell(Walk& w, std::size_t ui, const int* c, bool rgb,
                                                            std::uint8_t cell) noexcept {
  const std::uint64_t bit = std::uint64_t{1} << (ui & 63);
  const std::size_t word_index = ui >> 6;
  // The first RGB ray of this view to reach the cell marks it: true.
  const auto firstRgb = [&]() noexcept {
    std::uint64_t& word = seen_rgb_[word_index];
    if ((word & bit) != 0) return false;
    if (word == 0) touched_rgb_.push_back(static_cast<std::uint32_t>(word_index));
    word |= bit;
    return true;
  };
  const auto key = [&]() noexcept {
    const Eigen::Vector3i& lo = w.vol.minKey();
    return mapping::GridIndex{c[0] + lo.x(), c[1] + lo.y(), c[2] + lo.z()};
  };
  if (PlanningVolume::stateOf(cell) == mapping::VoxelState::kUnknown) {
    if (!w.all_in_v) {
      bool in_v = true;  // & not &&: six compares, one branch
      for (int a = 0; a < 3; ++a) in_v &= (c[a] >= w.count_lo[a]) & (c[a] <= w.count_hi[a]);
      if (!in_v) return true;  // outside V: UNKNOWN gains nothing
    }
    std::uint64_t& word = seen_[word_index];
    const std::uint64_t before = word;
    if (before == 0) touched_.push_back(static_cast<std::uint32_t>(word_index));
    word = before | bit;
    w.visible += (before & bit) == 0 ? 1u : 0u;  // new to this view
    if (rgb && firstRgb()) {
      w.out.semantic.unknown += discountAt(w.ctx, ui, key(), gain_.c_1, gain_.lambda_1, discount_1_);
    }
    return true;
  }
  if (rgb) {  // OCCUPIED
    if ((cell & PlanningVolume::kTargetClass) != 0) {
      target_hits_.push_back(static_cast<std::uint32_t>(ui));  // N_rays: the RGB rays ending here
      target_hit_weight_.push_back(ray_weight_);
    } else if ((cell & PlanningVolume::kOtherClass) != 0 && firstRgb()) {
      w.out.semantic.surround += discountAt(w.ctx, ui, key(), gain_.c_2, gain_.lambda_2, discount_2_);
    }
  }
  return false;
}

// Walks one ray to its end: the first OCCUPIED cell, the ray length, or (checked) the
// edge of the snapshot. The state lives in locals (registers) for the loop; each step
// takes the axis whose boundary comes first, with walkRay's tie-breaking.
template <bool kChecked>
void GainEvaluator::walkToEnd(Walk& w, const Ray& ray) noexcept {
  const std::uint8_t* cells = w.vol.cellData();
  const Eigen::Vector3i dims = w.vol.dims();
  constexpr auto kFree = static_cast<std::uint8_t>(mapping::VoxelState::kFree);
  float tx = ray.t_max[0], ty = ray.t_max[1], tz = ray.t_max[2];
  const float dtx = ray.t_delta[0], dty = ray.t_delta[1], dtz = ray.t_delta[2];
  const int sx = ray.step[0], sy = ray.step[1], sz = ray.step[2];
  const std::ptrdiff_t* const ix = ray.d_index[0];
  const std::ptrdiff_t* const iy = ray.d_index[1];
  const std::ptrdiff_t* const iz = ray.d_index[2];
  int c[3] = {ray.c[0], ray.c[1], ray.c[2]};
  std::ptrdiff_t i = ray.i;
  const float range = ray.range;
  const bool rgb = ray.rgb;
  std::uint64_t n = 0;
  for (;;) {
    const auto ui = static_cast<std::size_t>(i);
    const std::uint8_t cell = cells[ui];
    ++n;
    if ((cell & PlanningVolume::kStateMask) != kFree && !visitCell(w, ui, c, rgb, cell)) break;
    float t;
    if (ty < tx) {
      if (tz < ty) {
        t = tz, tz += dtz, i += iz[c[2] & 3], c[2] += sz;
      } else {
        t = ty, ty += dty, i += iy[c[1] & 3], c[1] += sy;
      }
    } else if (tz < tx) {
      t = tz, tz += dtz, i += iz[c[2] & 3], c[2] += sz;
    } else {
      t = tx, tx += dtx, i += ix[c[0] & 3], c[0] += sx;
    }
    if (!(t <= range)) break;
    if constexpr (kChecked) {
      if (c[0] < 0 || c[1] < 0 || c[2] < 0 || c[0] >= dims.x() || c[1] >= dims.y() || c[2] >= dims.z()) break;
    }
  }
  w.visited += n;
}

bool GainEvaluator::beginView(Walk& w, const RayGrid& grid, const Eigen::Vector3f& origin,
                              double yaw_rad) noexcept {
  const PlanningVolume& vol = w.vol;
  const GainContext& ctx = w.ctx;
  // Forget the previous view's marks: only the words it touched are non-zero.
  for (const std::uint32_t word : touched_) seen_[word] = 0;
  for (const std::uint32_t word : touched_rgb_) seen_rgb_[word] = 0;
  touched_.clear();
  touched_rgb_.clear();
  target_hits_.clear();
  target_hit_weight_.clear();
  indexed_distance_ = ctx.distance != nullptr && !ctx.distance->empty() &&
                      ctx.distance->indexedLike(vol.minKey(), vol.dims());
  if (!origin.allFinite() || !std::isfinite(yaw_rad)) return false;
  w.grid = &grid;
  w.origin = origin;
  w.o = vol.voxelIndexOf(origin);
  w.cos_yaw = static_cast<float>(std::cos(yaw_rad));
  w.sin_yaw = static_cast<float>(std::sin(yaw_rad));
  w.range = grid.max_range_m;
  // The unchecked walk needs every voxel within the ray length (+1 voxel) of the origin
  // inside the snapshot; views outside the flight volume take the checked walk, which
  // stops where the snapshot ends.
  const int reach = static_cast<int>(std::ceil(grid.max_range_m / vol.voxelSize())) + 1;
  w.unchecked = vol.contains({w.o.x - reach, w.o.y - reach, w.o.z - reach}) &&
                vol.contains({w.o.x + reach, w.o.y + reach, w.o.z + reach});
  w.skip = w.unchecked && ctx.skip_free_start;
  const Eigen::Vector3i lo = vol.minKey();
  const Eigen::Vector3i dims = vol.dims();
  const int count_min[3] = {ctx.count_min.x, ctx.count_min.y, ctx.count_min.z};
  const int count_max[3] = {ctx.count_max.x, ctx.count_max.y, ctx.count_max.z};
  for (int a = 0; a < 3; ++a) {
    // Clamped to the snapshot (V's default is "everywhere"), so the local bounds fit in int.
    w.count_lo[a] = std::max(count_min[a] - lo[a], -1);
    w.count_hi[a] = std::min(count_max[a] - lo[a], dims[a]);
  }
  w.all_in_v = w.count_lo[0] <= 0 && w.count_lo[1] <= 0 && w.count_lo[2] <= 0 &&
               w.count_hi[0] >= dims.x() - 1 && w.count_hi[1] >= dims.y() - 1 &&
               w.count_hi[2] >= dims.z() - 1;
  // Index deltas: inside a brick the cell offset changes by 1, 4, 16 (x, y, z); leaving
  // it adds a brick (64, 64·bricks_x, 64·bricks_x·bricks_y) and wraps the in-brick offset.
  const auto bx = static_cast<std::ptrdiff_t>(dims.x() / 4);
  const auto by = static_cast<std::ptrdiff_t>(dims.y() / 4);
  const std::ptrdiff_t inner[3] = {1, 4, 16};
  const std::ptrdiff_t brick[3] = {64, 64 * bx, 64 * bx * by};
  for (int a = 0; a < 3; ++a) {
    for (int k = 0; k < 4; ++k) {
      w.d_index[a][1][k] = k == 3 ? brick[a] - 3 * inner[a] : inner[a];
      w.d_index[a][0][k] = k == 0 ? -(brick[a] - 3 * inner[a]) : -inner[a];
    }
  }
  // The all-FREE cube around the view: the brick walks start at its edge.
  if (w.skip) w.t_free = vol.freeRadius(origin, 0.5f * w.range);
  return true;
}

void GainEvaluator::walkRays(Walk& w, std::size_t first, std::size_t last) noexcept {
  w.next = first;
  w.end = last;
  Ray ray;
  if (w.unchecked) {
    while (startRay(w, ray)) walkToEnd<false>(w, ray);
  } else {
    while (startRay(w, ray)) walkToEnd<true>(w, ray);
  }
}

NodeGain GainEvaluator::evaluate(const GainContext& ctx, const Viewpoint& vp) noexcept {
  const PlanningVolume& vol = *ctx.volume;
  Walk w{ctx, vol};
  if (!beginView(w, rays_, vp.p_W.cast<float>(), vp.yaw_rad)) return {};
  walkRays(w, 0, rays_.dirs_B.size());
  NodeGain out = w.out;
  out.visible = static_cast<double>(w.visible);
  voxels_visited_ += w.visited;

  // S_refine: η_tgt·f(m) per target voxel, with N_rays(m) = the (weighted) RGB rays that
  // ended in it.
  hit_order_.clear();
  for (std::size_t h = 0; h < target_hits_.size(); ++h)
    hit_order_.push_back(std::uint64_t{target_hits_[h]} << 32 | h);
  std::sort(hit_order_.begin(), hit_order_.end());
  for (std::size_t a = 0; a < hit_order_.size();) {
    const std::uint64_t cell = hit_order_[a] >> 32;
    double n_rays = 0.0;
    std::size_t b = a;
    for (; b < hit_order_.size() && (hit_order_[b] >> 32) == cell; ++b)
      n_rays += target_hit_weight_[hit_order_[b] & 0xFFFFFFFFu];
    const double weight = vol.targetWeight(static_cast<std::size_t>(cell));
    out.semantic.refine += gain_.eta_tgt * refineFactor(n_rays, gain_.n_exp, weight);
    a = b;
  }
  return out;
}

// S_refine of the window of `width` panorama columns from `first_column` (mod `columns`):
// N_rays(m) sums the weights of the window's RGB rays that ended in m (already in the
// exact grid's units). column_hits_ is sorted by cell.
double GainEvaluator::refineOfWindow(const PlanningVolume& vol, int first_column, int width,
                                     int columns) const noexcept {
  double refine = 0.0;
  const auto inWindow = [&](int c) { return ((c - first_column) % columns + columns) % columns < width; };
  for (std::size_t a = 0; a < column_hits_.size();) {
    const std::uint32_t cell = column_hits_[a].cell;
    double n_rays = 0.0;
    std::size_t b = a;
    for (; b < column_hits_.size() && column_hits_[b].cell == cell; ++b) {
      if (inWindow(static_cast<int>(column_hits_[b].column))) n_rays += column_hits_[b].weight;
    }
    if (n_rays > 0.0) refine += gain_.eta_tgt * refineFactor(n_rays, gain_.n_exp, vol.targetWeight(cell));
    a = b;
  }
  return refine;
}

// The heading of largest score and the plateau of scores within yaw.near_best of it
// around it (the target wholly in view over a range of headings). Ties between best
// headings: the one nearest `middle` (the window's centre; on the whole circle the first,
// which is the centre too).
GainEvaluator::Plateau GainEvaluator::bestPlateau(int headings, bool circle, int middle) const noexcept {
  const auto at = [&](int j) {
    return heading_score_[static_cast<std::size_t>(((j % headings) + headings) % headings)];
  };
  const auto offCentre = [&](int k) { return circle ? std::min(k, headings - k) : std::abs(k - middle); };
  int best = 0;
  for (int j = 1; j < headings; ++j) {
    const double d = at(j) - at(best);
    if (d > 1e-12 || (std::fabs(d) <= 1e-12 && offCentre(j) < offCentre(best))) best = j;
  }
  const double floor = at(best) - near_best_ * std::fabs(at(best));
  int lo = best, hi = best;
  const int reach = circle ? headings - 1 : headings;
  while (hi - lo + 1 < reach && (circle || hi + 1 < headings) && at(hi + 1) >= floor) ++hi;
  while (hi - lo + 1 < reach && (circle || lo > 0) && at(lo - 1) >= floor) --lo;
  return {best, lo, hi, circle && hi - lo + 1 >= reach};
}

HeadingChoice GainEvaluator::chooseHeading(const GainContext& ctx, const Eigen::Vector3d& p_W,
                                           const HeadingWindow& window) noexcept {
  const PanoramaGrid& pano = panorama_;
  const double step = pano.step_rad;
  const int all = pano.columns;
  const double frustum_rad = ctx.semantic ? rgb_hfov_rad_ : depth_hfov_rad_;
  const int width = std::clamp(static_cast<int>(std::lround(frustum_rad / step)), 1, all);
  const bool full = window.half_width_rad >= std::numbers::pi;
  int headings = full ? all : 2 * static_cast<int>(std::floor(window.half_width_rad / step + 1e-9)) + 1;
  int columns = headings + width - 1;
  const bool wraps = full || columns >= all;
  if (wraps) {
    columns = all;
    headings = std::min(headings, all);
  }
  // Column 0's azimuth; heading j looks along the middle of columns [j, j + width).
  const double heading0 = full ? window.center_rad : window.center_rad - (headings - 1) / 2 * step;
  const double column0 = heading0 - 0.5 * (width - 1) * step;
  HeadingChoice best{wrapAngle(window.center_rad), 0.0, static_cast<std::size_t>(headings)};
  Walk w{ctx, *ctx.volume};
  if (!beginView(w, pano.rays, p_W.cast<float>(), column0)) return best;
  const int row_begin = ctx.semantic ? pano.rgb_row_begin : 0;
  const int row_end = ctx.semantic ? pano.rgb_row_end : pano.rows;
  for (int c = 0; c < columns; ++c) {
    const double before =
        ctx.semantic ? w.out.semantic.unknown + w.out.semantic.surround : static_cast<double>(w.visible);
    const auto base = static_cast<std::size_t>(c) * static_cast<std::size_t>(pano.rows);
    walkRays(w, base + static_cast<std::size_t>(row_begin), base + static_cast<std::size_t>(row_end));
    const double after =
        ctx.semantic ? w.out.semantic.unknown + w.out.semantic.surround : static_cast<double>(w.visible);
    column_score_[static_cast<std::size_t>(c)] = after - before;
    column_hits_end_[static_cast<std::size_t>(c)] = static_cast<std::uint32_t>(target_hits_.size());
  }
  voxels_visited_ += w.visited;
  column_hits_.clear();
  if (ctx.semantic) {
    std::uint32_t from = 0;
    for (int c = 0; c < columns; ++c) {
      const std::uint32_t to = column_hits_end_[static_cast<std::size_t>(c)];
      for (std::uint32_t h = from; h < to; ++h) {
        column_hits_.push_back({target_hits_[h], static_cast<std::uint32_t>(c), target_hit_weight_[h]});
      }
      from = to;
    }
    std::sort(column_hits_.begin(), column_hits_.end(), [](const ColumnHit& a, const ColumnHit& b) {
      return a.cell < b.cell || (a.cell == b.cell && a.column < b.column);
    });
  }
  // Slide the frustum's width over the column sums.
  double sum = 0.0;
  for (int c = 0; c < width; ++c) sum += column_score_[static_cast<std::size_t>(c % columns)];
  for (int j = 0; j < headings; ++j) {
    if (j > 0) {
      sum += column_score_[static_cast<std::size_t>((j + width - 1) % columns)] -
             column_score_[static_cast<std::size_t>(j - 1)];
    }
    heading_score_[static_cast<std::size_t>(j)] =
        sum + (column_hits_.empty() ? 0.0 : refineOfWindow(*ctx.volume, j, width, columns));
  }
  // The plateau's middle centres what the view gains on its optical axis; with
  // yaw.face_target, an acquisition view takes the plateau's heading nearest the bearing
  // to the target instead. A plateau round the whole circle (nothing to gain anywhere,
  // say) has no middle: the best.
  const Plateau plateau = bestPlateau(headings, full, full ? 0 : (headings - 1) / 2);
  int pick = plateau.whole_circle ? plateau.best : plateau.lo + (plateau.hi - plateau.lo) / 2;
  const Eigen::Vector2d to_target = ctx.target_centre_W.head<2>() - p_W.head<2>();
  if (face_target_ && ctx.semantic && !plateau.whole_circle && to_target.allFinite() &&
      to_target.norm() > 1e-6) {
    const double bearing = std::atan2(to_target.y(), to_target.x());
    double nearest = std::numeric_limits<double>::infinity();
    for (int j = plateau.lo; j <= plateau.hi; ++j) {
      const double off = std::fabs(wrapAngle(heading0 + j * step - bearing));
      if (off < nearest - 1e-12) {
        nearest = off;
        pick = j;
      }
    }
  }
  const int best_j = ((pick % headings) + headings) % headings;
  best.score = heading_score_[static_cast<std::size_t>(best_j)];
  best.yaw_rad = wrapAngle(heading0 + best_j * step);
  return best;
}

NodeGain referenceGain(const mapping::SemanticTsdfMap& map, const GainContext& ctx, const RayGrid& rays,
                       const GainConfig& gain, const Viewpoint& vp) {
  struct Entry {
    mapping::VoxelView view;
    double rgb_rays = 0.0;  ///< weighted (RayGrid::ray_weight)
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
                  if (rgb) e.rgb_rays += rays.ray_weight[r];
                  return true;
                });
  }
  NodeGain out;
  for (const auto& [key, e] : seen) {
    const bool in_v = key.x >= ctx.count_min.x && key.x <= ctx.count_max.x && key.y >= ctx.count_min.y &&
                      key.y <= ctx.count_max.y && key.z >= ctx.count_min.z && key.z <= ctx.count_max.z;
    if (e.view.state == mapping::VoxelState::kUnknown && !in_v) continue;  // outside V: nothing
    if (e.view.state == mapping::VoxelState::kUnknown) out.visible += 1.0;
    if (e.rgb_rays <= 0.0) continue;
    const SemanticCase kind = caseOf(e.view, ctx.target_class);
    const double d = kind == SemanticCase::kRefine ? 0.0 : distanceOf(ctx, key);
    const double weight = e.view.tsdf != nullptr ? e.view.tsdf->weight : 0.0;
    addSemanticGain(kind, d, e.rgb_rays, weight, gain, out.semantic);
  }
  return out;
}

}  // namespace snbv::planning
