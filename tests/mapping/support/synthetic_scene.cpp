#include "synthetic_scene.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace snbv::testing {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kPi = 3.14159265358979323846;

// Slab test; returns the entry distance (> 1e-9) or +inf.
double rayBox(const Eigen::Vector3d& o, const Eigen::Vector3d& d, const Eigen::Vector3d& lo,
              const Eigen::Vector3d& hi) {
  double t0 = -kInf, t1 = kInf;
  for (int a = 0; a < 3; ++a) {
    if (std::abs(d[a]) < 1e-12) {
      if (o[a] < lo[a] || o[a] > hi[a]) return kInf;
      continue;
    }
    double ta = (lo[a] - o[a]) / d[a], tb = (hi[a] - o[a]) / d[a];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
  }
  if (t0 > t1 || t1 < 1e-9) return kInf;
  return t0 > 1e-9 ? t0 : kInf;  // origin inside: no entry hit
}

// Exit distance from the inside of a box (the room's walls).
double rayRoom(const Eigen::Vector3d& o, const Eigen::Vector3d& d, const Eigen::Vector3d& lo,
               const Eigen::Vector3d& hi) {
  double t = kInf;
  for (int a = 0; a < 3; ++a) {
    if (d[a] > 1e-12)
      t = std::min(t, (hi[a] - o[a]) / d[a]);
    else if (d[a] < -1e-12)
      t = std::min(t, (lo[a] - o[a]) / d[a]);
  }
  return t > 0.0 ? t : kInf;
}

double rayPlane(const Eigen::Vector3d& o, const Eigen::Vector3d& d, const ScenePlane& p) {
  const double den = p.normal_W.dot(d);
  if (std::abs(den) < 1e-12) return kInf;
  const double t = (p.offset_m - p.normal_W.dot(o)) / den;
  return t > 1e-9 ? t : kInf;
}

double rayCylinder(const Eigen::Vector3d& o, const Eigen::Vector3d& d, const SceneCylinder& c) {
  double best = kInf;
  const double ox = o.x() - c.center_xy.x(), oy = o.y() - c.center_xy.y();
  const double a = d.x() * d.x() + d.y() * d.y();
  if (a > 1e-12) {
    const double b = 2.0 * (ox * d.x() + oy * d.y());
    const double cc = ox * ox + oy * oy - c.radius_m * c.radius_m;
    const double disc = b * b - 4.0 * a * cc;
    if (disc >= 0.0) {
      const double t = (-b - std::sqrt(disc)) / (2.0 * a);
      if (t > 1e-9) {
        const double z = o.z() + t * d.z();
        if (z >= c.z_min_m && z <= c.z_max_m) best = t;
      }
    }
  }
  // Caps.
  if (std::abs(d.z()) > 1e-12) {
    for (double zc : {c.z_min_m, c.z_max_m}) {
      const double t = (zc - o.z()) / d.z();
      if (t > 1e-9 && t < best) {
        const double x = ox + t * d.x(), y = oy + t * d.y();
        if (x * x + y * y <= c.radius_m * c.radius_m) best = t;
      }
    }
  }
  return best;
}
}  // namespace

SceneHit Scene::cast(const Eigen::Vector3d& o, const Eigen::Vector3d& d) const {
  SceneHit best;
  if (has_room) best.t = rayRoom(o, d, room_min_W, room_max_W);
  for (const ScenePlane& p : planes) {
    const double t = rayPlane(o, d, p);
    if (t < best.t) best = {t, p.instance, p.class_id};
  }
  for (const SceneBox& b : boxes) {
    const double t = rayBox(o, d, b.min_W, b.max_W);
    if (t < best.t) best = {t, b.instance, b.class_id};
  }
  for (const SceneCylinder& c : cylinders) {
    const double t = rayCylinder(o, d, c);
    if (t < best.t) best = {t, c.instance, c.class_id};
  }
  return best;
}

bool Scene::insideSolid(const Eigen::Vector3d& p) const {
  if (has_room && ((p.array() < room_min_W.array()).any() || (p.array() > room_max_W.array()).any()))
    return true;
  for (const SceneBox& b : boxes) {
    if ((p.array() >= b.min_W.array()).all() && (p.array() <= b.max_W.array()).all()) return true;
  }
  for (const SceneCylinder& c : cylinders) {
    if (p.z() >= c.z_min_m && p.z() <= c.z_max_m && (p.head<2>() - c.center_xy).norm() <= c.radius_m)
      return true;
  }
  return false;
}

Scene furnishedRoom() {
  Scene s;
  // COCO ids: 1 person, 57 chair, 58 couch, 61 dining table, 73 refrigerator, 74 book.
  auto box = [&](Eigen::Vector3d lo, Eigen::Vector3d hi, std::uint16_t inst, ClassId cls) {
    s.boxes.push_back({lo, hi, inst, cls});
  };
  box({3.5, 4.0, 0.70}, {5.5, 5.0, 0.76}, 1, 61);  // table top
  for (double x : {3.55, 5.40}) {
    for (double y : {4.05, 4.90}) box({x, y, 0.0}, {x + 0.05, y + 0.05, 0.70}, 1, 61);  // legs
  }
  box({3.0, 4.2, 0.0}, {3.4, 4.6, 0.45}, 2, 57);   // chair seat block
  box({3.0, 4.2, 0.45}, {3.05, 4.6, 1.0}, 2, 57);  // chair back
  box({5.7, 4.4, 0.0}, {6.1, 4.8, 0.45}, 3, 57);
  box({6.05, 4.4, 0.45}, {6.1, 4.8, 1.0}, 3, 57);
  box({0.2, 7.0, 0.0}, {1.1, 9.5, 0.45}, 4, 58);                             // couch seat
  box({0.0, 7.0, 0.45}, {0.3, 9.5, 0.90}, 4, 58);                            // couch back
  box({9.4, 1.0, 0.0}, {10.0, 3.5, 2.0}, 5, 74);                             // shelves (books)
  box({9.2, 8.5, 0.0}, {10.0, 9.3, 1.8}, 6, 73);                             // refrigerator
  box({6.5, 0.0, 0.0}, {8.0, 0.6, 0.9}, 0, kBackgroundClass);                // counter
  s.cylinders.push_back({{7.0, 7.0}, 0.22, 0.0, 1.75, 7, 1});                // person
  s.cylinders.push_back({{2.0, 2.0}, 0.15, 0.0, 2.5, 0, kBackgroundClass});  // pillar
  s.cylinders.push_back({{8.0, 5.0}, 0.15, 0.0, 2.5, 0, kBackgroundClass});  // pillar
  return s;
}

PinholeIntrinsics intrinsicsFromFov(int w, int h, double hfov_deg, double vfov_deg) {
  PinholeIntrinsics k;
  k.width_px = w;
  k.height_px = h;
  k.fx_px = (w / 2.0) / std::tan(hfov_deg * kPi / 360.0);
  k.fy_px = (h / 2.0) / std::tan(vfov_deg * kPi / 360.0);
  k.cx_px = (w - 1) / 2.0;
  k.cy_px = (h - 1) / 2.0;
  return k;
}

PinholeIntrinsics d435Intrinsics(int w, int h) {
  return intrinsicsFromFov(w, h, 87.0, 58.0);
}

Eigen::Isometry3d lookAt(const Eigen::Vector3d& eye, const Eigen::Vector3d& target) {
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

Eigen::Isometry3d cameraPose(const Eigen::Vector3d& p, double yaw, double pitch) {
  const Eigen::Vector3d fwd(std::cos(yaw) * std::cos(pitch), std::sin(yaw) * std::cos(pitch),
                            std::sin(pitch));
  return lookAt(p, p + fwd);
}

std::vector<Eigen::Isometry3d> roomPath(int count) {
  std::vector<Eigen::Isometry3d> poses;
  for (int i = 0; i < count; ++i) {
    const double s = static_cast<double>(i) / static_cast<double>(count);
    const double a = 2.0 * kPi * s;
    const Eigen::Vector3d p(5.0 + 2.6 * std::cos(a), 5.0 + 2.6 * std::sin(a), 1.4 + 0.2 * std::sin(3.0 * a));
    const double yaw = a + 0.5 * kPi + 1.2 * std::sin(2.0 * a);  // along the loop, swinging
    poses.push_back(cameraPose(p, yaw, -0.15 + 0.1 * std::cos(5.0 * a)));
  }
  return poses;
}

DepthImage RenderedFrame::depth() const {
  DepthImage d;
  d.intrinsics = intrinsics;
  d.depth_m = depth_m.data();
  d.T_W_C = T_W_C;
  return d;
}

LabelImage RenderedFrame::labels() const {
  LabelImage l;
  l.width_px = intrinsics.width_px;
  l.height_px = intrinsics.height_px;
  l.instance = instance.data();
  l.class_id = class_id.data();
  return l;
}

RenderedFrame render(const Scene& scene, const PinholeIntrinsics& k, const Eigen::Isometry3d& T_W_C,
                     double rgb_hfov_deg, double rgb_vfov_deg) {
  RenderedFrame f;
  f.intrinsics = k;
  f.T_W_C = T_W_C;
  const std::size_t n = static_cast<std::size_t>(k.width_px) * static_cast<std::size_t>(k.height_px);
  f.depth_m.assign(n, 0.0f);
  f.instance.assign(n, kNotSeenByRgb);
  f.class_id.assign(n, kBackgroundClass);
  const double tx = std::tan(0.5 * rgb_hfov_deg * kPi / 180.0),
               ty = std::tan(0.5 * rgb_vfov_deg * kPi / 180.0);
  const Eigen::Vector3d o = T_W_C.translation();
  for (int v = 0; v < k.height_px; ++v) {
    for (int u = 0; u < k.width_px; ++u) {
      const Eigen::Vector3d ray_C((u - k.cx_px) / k.fx_px, (v - k.cy_px) / k.fy_px, 1.0);
      const Eigen::Vector3d dir_W = (T_W_C.linear() * ray_C).normalized();
      const SceneHit hit = scene.cast(o, dir_W);
      const std::size_t i =
          static_cast<std::size_t>(v) * static_cast<std::size_t>(k.width_px) + static_cast<std::size_t>(u);
      f.depth_m[i] =
          hit.hit() ? static_cast<float>(hit.t / ray_C.norm()) : std::numeric_limits<float>::infinity();
      if (std::abs(ray_C.x()) <= tx && std::abs(ray_C.y()) <= ty) {
        f.instance[i] = hit.instance;
        f.class_id[i] = hit.class_id;
      }
    }
  }
  return f;
}

}  // namespace snbv::testing
