#include "snbv/planning/gain_evaluator.hpp"

#include <cmath>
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

GainEvaluator::GainEvaluator(const CameraConfig& camera, const GainConfig& gain, double voxel_size_m)
    : rays_(RayGrid::make(camera, gain)), gain_(gain) {
  half_ = static_cast<int>(std::ceil(camera.max_range_m / voxel_size_m)) + 2;
  side_ = 2 * half_ + 1;
  const auto cells = static_cast<std::size_t>(side_) * static_cast<std::size_t>(side_) * static_cast<std::size_t>(side_);
  stamp_.assign(cells, 0u);
  rgb_rays_.assign(cells, 0u);
  // Each RGB ray adds at most one new voxel per step: bound by rays × steps along a ray.
  rgb_seen_.reserve(std::min<std::size_t>(cells, rays_.dirs_B.size() * static_cast<std::size_t>(2 * side_)));
}

NodeGain GainEvaluator::evaluate(const GainContext& ctx, const Viewpoint& vp) noexcept {
  NodeGain out;
  const mapping::SemanticTsdfMap& map = *ctx.map;
  if (++current_stamp_ == 0) {  // wrapped after 2³² views: start the stamps afresh
    std::fill(stamp_.begin(), stamp_.end(), 0u);
    current_stamp_ = 1;
  }
  const std::uint32_t stamp = current_stamp_;
  const Eigen::Vector3f origin = vp.p_W.cast<float>();
  const mapping::GridIndex centre = map.voxelIndexOf(origin);
  const auto c = static_cast<float>(std::cos(vp.yaw_rad));
  const auto s = static_cast<float>(std::sin(vp.yaw_rad));
  const auto side = static_cast<std::uint32_t>(side_);
  rgb_seen_.clear();
  std::uint64_t visible = 0;

  for (std::size_t r = 0; r < rays_.dirs_B.size(); ++r) {
    const bool rgb = ctx.semantic && rays_.in_rgb[r] != 0;
    const Eigen::Vector3f dir = rotateYaw(rays_.dirs_B[r], c, s);
    const auto result = map.castRay(origin, dir, rays_.max_range_m, [&](const mapping::GridIndex& v, const mapping::VoxelView& view) {
      const auto lx = static_cast<std::uint32_t>(v.x - centre.x + half_);
      const auto ly = static_cast<std::uint32_t>(v.y - centre.y + half_);
      const auto lz = static_cast<std::uint32_t>(v.z - centre.z + half_);
      const std::uint32_t cell = (lz * side + ly) * side + lx;  // always inside: range < half_
      if (stamp_[cell] != stamp) {
        stamp_[cell] = stamp;
        rgb_rays_[cell] = 0;
        if (view.state == mapping::VoxelState::kUnknown) ++visible;
      }
      if (rgb) {
        if (rgb_rays_[cell] == 0) rgb_seen_.push_back({v, cell, view});
        if (rgb_rays_[cell] < 0xFFFF) ++rgb_rays_[cell];
      }
      return true;
    });
    voxels_visited_ += result.voxels_visited;
  }
  out.visible = static_cast<double>(visible);
  for (const Seen& seen : rgb_seen_) {
    const SemanticCase kind = caseOf(seen.view, ctx.target_class);
    if (kind == SemanticCase::kNone) continue;
    const double d = kind == SemanticCase::kRefine ? 0.0 : distanceOf(ctx, seen.key);
    const double weight = seen.view.tsdf != nullptr ? seen.view.tsdf->weight : 0.0;
    addSemanticGain(kind, d, rgb_rays_[seen.cell], weight, gain_, out.semantic);
  }
  return out;
}

NodeGain referenceGain(const GainContext& ctx, const RayGrid& rays, const GainConfig& gain, const Viewpoint& vp) {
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
    ctx.map->castRay(origin, rotateYaw(rays.dirs_B[r], c, s), rays.max_range_m,
                     [&](const mapping::GridIndex& v, const mapping::VoxelView& view) {
                       Entry& e = seen[v];
                       e.view = view;
                       if (rgb) ++e.rgb_rays;
                       return true;
                     });
  }
  NodeGain out;
  for (const auto& [key, e] : seen) {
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
