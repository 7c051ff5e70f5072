#include "snbv/sim_hil/ground_truth.hpp"

#include <algorithm>
#include <cmath>

#include "shapes.hpp"

namespace snbv::sim {

bool triangleBoxOverlap(const Eigen::Vector3d& centre, const Eigen::Vector3d& half, const Eigen::Vector3d& a,
                        const Eigen::Vector3d& b, const Eigen::Vector3d& c) noexcept {
  const Eigen::Vector3d v0 = a - centre, v1 = b - centre, v2 = c - centre;
  const Eigen::Vector3d e[3] = {v1 - v0, v2 - v1, v0 - v2};
  // 9 axes: box edges × triangle edges.
  for (int i = 0; i < 3; ++i) {
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d axis = Eigen::Vector3d::Unit(i).cross(e[k]);
      const double p0 = axis.dot(v0), p1 = axis.dot(v1), p2 = axis.dot(v2);
      const double r = half.dot(axis.cwiseAbs());
      if (std::min({p0, p1, p2}) > r || std::max({p0, p1, p2}) < -r) return false;
    }
  }
  // 3 axes: the box's faces.
  for (int i = 0; i < 3; ++i) {
    if (std::min({v0[i], v1[i], v2[i]}) > half[i] || std::max({v0[i], v1[i], v2[i]}) < -half[i]) return false;
  }
  // The triangle's plane.
  const Eigen::Vector3d n = e[0].cross(e[1]);
  const double d = n.dot(v0);
  const double r = half.dot(n.cwiseAbs());
  return std::abs(d) <= r;
}

namespace {

/// Triangle/box overlap against many boxes of one size: the 13 separating axes' projections
/// of the triangle and radii of the box are computed once per triangle, so a voxel costs a
/// dot product per axis.
class TriangleBoxTester {
 public:
  TriangleBoxTester(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                    const Eigen::Vector3d& half) {
    const Eigen::Vector3d e[3] = {b - a, c - b, a - c};
    int k = 0;
    axes_[k++] = e[0].cross(e[1]);  // the plane first: it rejects most voxels of big triangles
    for (int i = 0; i < 3; ++i) axes_[k++] = Eigen::Vector3d::Unit(i);  // the box's faces
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) axes_[k++] = Eigen::Vector3d::Unit(i).cross(e[j]);
    }
    for (int i = 0; i < kAxes; ++i) {
      const double p0 = axes_[i].dot(a), p1 = axes_[i].dot(b), p2 = axes_[i].dot(c);
      lo_[i] = std::min({p0, p1, p2});
      hi_[i] = std::max({p0, p1, p2});
      r_[i] = half.dot(axes_[i].cwiseAbs());
    }
  }
  [[nodiscard]] bool overlaps(const Eigen::Vector3d& centre) const noexcept {
    for (int i = 0; i < kAxes; ++i) {
      const double pc = axes_[i].dot(centre);
      if (lo_[i] - pc > r_[i] || hi_[i] - pc < -r_[i]) return false;
    }
    return true;
  }

 private:
  static constexpr int kAxes = 13;
  Eigen::Vector3d axes_[kAxes];
  double lo_[kAxes], hi_[kAxes], r_[kAxes];
};

}  // namespace

namespace {

/// 1 where an occupied voxel lies within `r` voxels along every axis (a box dilation of
/// the occupancy, one separable pass per axis).
std::vector<std::uint8_t> dilatedOccupancy(const GroundTruthVoxels& g, int r) {
  std::vector<std::uint8_t> out(g.state.size());
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = g.state[i] != VoxelTruth::kFree ? 1 : 0;
  for (int axis = 0; axis < 3 && r > 0; ++axis) {
    const std::vector<std::uint8_t> in = out;
    for (int z = 0; z < g.dims.z(); ++z) {
      for (int y = 0; y < g.dims.y(); ++y) {
        for (int x = 0; x < g.dims.x(); ++x) {
          Eigen::Vector3i v(x, y, z);
          const int c = v[axis];
          std::uint8_t any = 0;
          for (int k = std::max(0, c - r); k <= std::min(g.dims[axis] - 1, c + r) && any == 0; ++k) {
            v[axis] = k;
            any = in[g.index(v.x(), v.y(), v.z())];
          }
          out[g.index(x, y, z)] = any;
        }
      }
    }
  }
  return out;
}

/// The ray of seeableVoxels from voxel `start` along unit `dir`.
bool rayReachesFlightVolume(const GroundTruthVoxels& g, const Eigen::Vector3i& start,
                            const Eigen::Vector3d& dir, const SightConfig& sight,
                            const std::vector<std::uint8_t>& too_close) {
  const Eigen::Vector3d c = g.centre(start.x(), start.y(), start.z());
  const double step_m = 0.5 * g.voxel_size_m;
  for (double t_m = step_m; t_m <= sight.max_range_m; t_m += step_m) {
    const Eigen::Vector3d p = c + t_m * dir;
    Eigen::Vector3i v;
    if (!g.voxelOf(p, &v)) return false;
    const bool touching_start = ((v - start).cwiseAbs().array() <= 1).all();
    if (!touching_start && g.occupiedAt(v)) return false;
    if (sight.flight_W.contains(p) && too_close[g.index(v.x(), v.y(), v.z())] == 0) return true;
  }
  return false;
}

}  // namespace

std::vector<bool> seeableVoxels(const GroundTruthVoxels& g, std::span<const Eigen::Vector3i> voxels,
                                const SightConfig& sight) {
  std::vector<Eigen::Vector3d> dirs;
  const double half_rad = 0.5 * sight.vfov_deg * std::acos(-1.0) / 180.0;
  for (int j = 0; j < std::max(1, sight.elevations); ++j) {
    const double e = sight.elevations < 2 ? 0.0 : -half_rad + 2.0 * half_rad * j / (sight.elevations - 1);
    for (int i = 0; i < std::max(1, sight.azimuths); ++i) {
      const double a = 2.0 * std::acos(-1.0) * i / std::max(1, sight.azimuths);
      dirs.emplace_back(std::cos(e) * std::cos(a), std::cos(e) * std::sin(a), std::sin(e));
    }
  }
  const int r = static_cast<int>(std::ceil(std::max(0.0, sight.clearance_m) / g.voxel_size_m - 1e-9));
  const std::vector<std::uint8_t> too_close = dilatedOccupancy(g, r);
  std::vector<bool> seeable(voxels.size(), false);
  for (std::size_t n = 0; n < voxels.size(); ++n) {
    for (const auto& d : dirs) {
      if (rayReachesFlightVolume(g, voxels[n], d, sight, too_close)) {
        seeable[n] = true;
        break;
      }
    }
  }
  return seeable;
}

bool GroundTruthVoxels::voxelOf(const Eigen::Vector3d& p_W, Eigen::Vector3i* v) const noexcept {
  const Eigen::Vector3d q = (p_W - origin_W) / voxel_size_m;
  for (int i = 0; i < 3; ++i) {
    const double f = std::floor(q[i]);
    if (!(f >= 0.0 && f < dims[i])) return false;
    (*v)[i] = static_cast<int>(f);
  }
  return true;
}

Result<GroundTruthVoxels, std::string> voxelise(const Scene& scene, double voxel_size_m,
                                                std::size_t max_voxels) {
  if (!(voxel_size_m > 0.0)) return Err{std::string("voxel size must be > 0")};
  if (scene.truth.size() > GroundTruthVoxels::kMaxTargets) return Err{std::string("more than 8 targets")};
  GroundTruthVoxels g;
  g.voxel_size_m = voxel_size_m;
  g.origin_W = scene.room_W.min();
  const Eigen::Vector3d n = (scene.room_W.sizes() / voxel_size_m).array().ceil();
  if (n.prod() > static_cast<double>(max_voxels))
    return Err{std::string("grid too large for the voxel size")};
  g.dims = n.cast<int>().cwiseMax(1);
  const auto count = static_cast<std::size_t>(g.dims.prod());
  g.state.assign(count, VoxelTruth::kFree);
  g.instance.assign(count, 0);
  g.class_id.assign(count, kBackgroundClass);
  g.roi_bits.assign(count, 0);
  g.roi.assign(scene.truth.size(), {});

  const Eigen::Vector3d half = Eigen::Vector3d::Constant(0.5 * voxel_size_m * (1.0 + 1e-6));
  auto clampIndex = [&](double w, int axis) {
    return std::clamp(static_cast<int>(std::floor((w - g.origin_W[axis]) / voxel_size_m)), 0,
                      g.dims[axis] - 1);
  };
  auto inGrid = [&](const Eigen::AlignedBox3d& box) {
    for (int i = 0; i < 3; ++i) {
      if (box.max()[i] < g.origin_W[i] - voxel_size_m ||
          box.min()[i] > g.origin_W[i] + (g.dims[i] + 1) * voxel_size_m) {
        return false;
      }
    }
    return true;
  };

  // Surfaces.
  for (std::size_t t = 0; t < scene.triangles.size(); ++t) {
    const auto& tri = scene.triangles[t];
    const Eigen::Vector3d a = scene.vertices_W[tri[0]].cast<double>();
    const Eigen::Vector3d b = scene.vertices_W[tri[1]].cast<double>();
    const Eigen::Vector3d c = scene.vertices_W[tri[2]].cast<double>();
    Eigen::AlignedBox3d box(a);
    box.extend(b);
    box.extend(c);
    if (!inGrid(box)) continue;
    const SceneObject& obj = scene.objects[scene.triangle_object[t]];
    const TriangleBoxTester tester(a, b, c, half);
    const Eigen::Vector3i lo(clampIndex(box.min().x() - half.x(), 0), clampIndex(box.min().y() - half.y(), 1),
                             clampIndex(box.min().z() - half.z(), 2));
    const Eigen::Vector3i hi(clampIndex(box.max().x() + half.x(), 0), clampIndex(box.max().y() + half.y(), 1),
                             clampIndex(box.max().z() + half.z(), 2));
    for (int z = lo.z(); z <= hi.z(); ++z) {
      for (int y = lo.y(); y <= hi.y(); ++y) {
        for (int x = lo.x(); x <= hi.x(); ++x) {
          if (!tester.overlaps(g.centre(x, y, z))) continue;
          const std::size_t i = g.index(x, y, z);
          // A voxel shared by an object and the background belongs to the object.
          if (g.state[i] != VoxelTruth::kSurface || (g.instance[i] == 0 && obj.instance_id != 0)) {
            g.state[i] = VoxelTruth::kSurface;
            g.instance[i] = obj.instance_id;
            g.class_id[i] = obj.class_id;
          }
        }
      }
    }
  }

  // Interiors of primitives.
  for (const auto& prim : scene.primitives) {
    const Eigen::Vector3d e =
        prim.T_W_P.linear().cwiseAbs() *
        (prim.part.shape == Shape::kBox
             ? 0.5 * Eigen::Vector3d(prim.part.size_m[0], prim.part.size_m[1], prim.part.size_m[2])
             : Eigen::Vector3d(prim.part.radius_m, prim.part.radius_m,
                               0.5 * prim.part.length_m + prim.part.radius_m));
    const Eigen::AlignedBox3d box(prim.T_W_P.translation() - e, prim.T_W_P.translation() + e);
    if (!inGrid(box)) continue;
    const Eigen::Isometry3d T_P_W = prim.T_W_P.inverse();
    for (int z = clampIndex(box.min().z(), 2); z <= clampIndex(box.max().z(), 2); ++z) {
      for (int y = clampIndex(box.min().y(), 1); y <= clampIndex(box.max().y(), 1); ++y) {
        for (int x = clampIndex(box.min().x(), 0); x <= clampIndex(box.max().x(), 0); ++x) {
          const std::size_t i = g.index(x, y, z);
          if (g.state[i] != VoxelTruth::kFree) continue;
          if (detail::signedDistanceLocal(prim.part, T_P_W * g.centre(x, y, z)) < 0.0) {
            g.state[i] = VoxelTruth::kInterior;
          }
        }
      }
    }
  }

  // Counts, then ROI membership over each ROI's own voxel range.
  for (const VoxelTruth v : g.state) {
    switch (v) {
      case VoxelTruth::kFree: ++g.free_count; break;
      case VoxelTruth::kSurface: ++g.surface_count; break;
      case VoxelTruth::kInterior: ++g.interior_count; break;
    }
  }
  for (std::size_t k = 0; k < scene.truth.size(); ++k) {
    const Eigen::AlignedBox3d& roi = scene.truth[k].roi_W;
    RoiVoxelCounts& r = g.roi[k];
    for (int z = clampIndex(roi.min().z(), 2); z <= clampIndex(roi.max().z(), 2); ++z) {
      for (int y = clampIndex(roi.min().y(), 1); y <= clampIndex(roi.max().y(), 1); ++y) {
        for (int x = clampIndex(roi.min().x(), 0); x <= clampIndex(roi.max().x(), 0); ++x) {
          if (!roi.contains(g.centre(x, y, z))) continue;
          const std::size_t i = g.index(x, y, z);
          g.roi_bits[i] = static_cast<std::uint8_t>(g.roi_bits[i] | (1u << k));
          switch (g.state[i]) {
            case VoxelTruth::kFree: ++r.free; break;
            case VoxelTruth::kSurface:
              ++r.surface;
              if (g.instance[i] == scene.truth[k].instance_id) ++r.target_surface;
              break;
            case VoxelTruth::kInterior: ++r.interior; break;
          }
        }
      }
    }
  }
  return g;
}

}  // namespace snbv::sim
