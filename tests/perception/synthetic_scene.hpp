#pragma once
// Synthetic frames for the perception tests and benchmark: a tiny ray caster over planes
// and axis-aligned boxes that renders a depth image (z-depth, m) and, for any camera, the
// object id seen at each pixel (from which tests build instance masks, or "map
// predictions" that stand in for ray casting the labelled map).

#include <Eigen/Geometry>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <vector>

#include "snbv/msgs/frames.hpp"

namespace snbv::testing {

inline constexpr int kNoObject = -1;

struct Plane {
  Eigen::Vector3d normal;  // unit, world frame
  double offset_m;         // points x with normal·x = offset
  int object;
};

struct Box {
  Eigen::Vector3d min_m;
  Eigen::Vector3d max_m;
  int object;
};

/// Intrinsics of a pinhole camera with the given fields of view; pixel (0, 0) centred on
/// the first pixel, so the optical axis passes through ((w−1)/2, (h−1)/2).
inline PinholeIntrinsics intrinsicsFromFov(int w, int h, double hfov_deg, double vfov_deg) {
  PinholeIntrinsics k;
  k.width_px = w;
  k.height_px = h;
  k.fx_px = (w / 2.0) / std::tan(hfov_deg * std::numbers::pi / 360.0);
  k.fy_px = (h / 2.0) / std::tan(vfov_deg * std::numbers::pi / 360.0);
  k.cx_px = (w - 1) / 2.0;
  k.cy_px = (h - 1) / 2.0;
  return k;
}

/// Camera pose looking from `eye` at `target` (optical z forward, y down; world z up).
inline Eigen::Isometry3d lookAt(const Eigen::Vector3d& eye, const Eigen::Vector3d& target) {
  const Eigen::Vector3d z = (target - eye).normalized();
  Eigen::Vector3d x = z.cross(Eigen::Vector3d::UnitZ());
  if (x.norm() < 1e-9) x = Eigen::Vector3d::UnitX();
  x.normalize();
  const Eigen::Vector3d y = z.cross(x);
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear().col(0) = x;
  T.linear().col(1) = y;
  T.linear().col(2) = z;
  T.translation() = eye;
  return T;
}

struct Hit {
  double t = std::numeric_limits<double>::infinity();  // along a ray with camera-z component 1
  int object = kNoObject;
};

class Scene {
 public:
  std::vector<Plane> planes;
  std::vector<Box> boxes;

  [[nodiscard]] Hit cast(const Eigen::Vector3d& o, const Eigen::Vector3d& d) const {
    Hit best;
    for (const Plane& p : planes) {
      const double den = p.normal.dot(d);
      if (std::abs(den) < 1e-12) continue;
      const double t = (p.offset_m - p.normal.dot(o)) / den;
      if (t > 1e-9 && t < best.t) best = {t, p.object};
    }
    for (const Box& b : boxes) {
      double t0 = 0.0;
      double t1 = std::numeric_limits<double>::infinity();
      bool miss = false;
      for (int a = 0; a < 3 && !miss; ++a) {
        if (std::abs(d[a]) < 1e-12) {
          miss = o[a] < b.min_m[a] || o[a] > b.max_m[a];
          continue;
        }
        double ta = (b.min_m[a] - o[a]) / d[a];
        double tb = (b.max_m[a] - o[a]) / d[a];
        if (ta > tb) std::swap(ta, tb);
        t0 = std::max(t0, ta);
        t1 = std::min(t1, tb);
        miss = t0 > t1;
      }
      if (!miss && t0 > 1e-9 && t0 < best.t) best = {t0, b.object};
    }
    return best;
  }

  /// Renders z-depth (m, 0 for no hit) and the object id per pixel of a camera at T_W_C.
  void render(const PinholeIntrinsics& k, const Eigen::Isometry3d& T_W_C, std::vector<float>* depth_m,
              std::vector<int>* object) const {
    const auto n = static_cast<std::size_t>(k.width_px) * static_cast<std::size_t>(k.height_px);
    if (depth_m != nullptr) depth_m->assign(n, 0.0f);
    if (object != nullptr) object->assign(n, kNoObject);
    const Eigen::Vector3d o = T_W_C.translation();
    for (int v = 0; v < k.height_px; ++v) {
      for (int u = 0; u < k.width_px; ++u) {
        const Eigen::Vector3d ray_C((u - k.cx_px) / k.fx_px, (v - k.cy_px) / k.fy_px, 1.0);
        const Hit h = cast(o, T_W_C.linear() * ray_C);
        const std::size_t i =
            static_cast<std::size_t>(v) * static_cast<std::size_t>(k.width_px) + static_cast<std::size_t>(u);
        if (h.object == kNoObject) continue;
        if (depth_m != nullptr) (*depth_m)[i] = static_cast<float>(h.t);
        if (object != nullptr) (*object)[i] = h.object;
      }
    }
  }
};

}  // namespace snbv::testing
