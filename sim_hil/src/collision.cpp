#include "snbv/sim_hil/collision.hpp"

#include <algorithm>
#include <limits>

#include "shapes.hpp"

namespace snbv::sim {

namespace {

// Closest point on triangle (a, b, c) to p (Ericson, Real-Time Collision Detection, 5.1.5).
Eigen::Vector3d closestOnTriangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                  const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + ab * (d1 / (d1 - d3));
  const Eigen::Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + ac * (d2 / (d2 - d6));
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) return b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)));
  const double denom = 1.0 / (va + vb + vc);
  return a + ab * (vb * denom) + ac * (vc * denom);
}

double meshDistance(const Scene& scene, const Eigen::Vector3d& p_W, std::uint32_t* object) {
  double best = std::numeric_limits<double>::infinity();
  for (const std::uint32_t t : scene.mesh_triangles) {
    const auto& tri = scene.triangles[t];
    const Eigen::Vector3d a = scene.vertices_W[tri[0]].cast<double>(),
                          b = scene.vertices_W[tri[1]].cast<double>(),
                          c = scene.vertices_W[tri[2]].cast<double>();
    const double d = (closestOnTriangle(p_W, a, b, c) - p_W).norm();
    if (d < best) {
      best = d;
      *object = scene.triangle_object[t];
    }
  }
  return best;
}

}  // namespace

CollisionMonitor::CollisionMonitor(const Scene& scene, double body_radius_m)
    : scene_(scene), radius_m_(body_radius_m) {
  prim_bounds_.reserve(scene.primitives.size());
  for (const auto& prim : scene.primitives) {
    Eigen::AlignedBox3d b = detail::primitiveBounds(prim.part, prim.T_W_P);
    b.min() -= Eigen::Vector3d::Constant(radius_m_);
    b.max() += Eigen::Vector3d::Constant(radius_m_);
    prim_bounds_.push_back(b);
  }
}

double CollisionMonitor::clearance(const Eigen::Vector3d& p_W, std::uint32_t* object) const noexcept {
  double best = std::numeric_limits<double>::infinity();
  std::uint32_t best_object = 0;
  for (const auto& prim : scene_.primitives) {
    const double d = signedDistance(prim, p_W);
    if (d < best) {
      best = d;
      best_object = prim.object;
    }
  }
  std::uint32_t mesh_object = 0;
  if (const double d = meshDistance(scene_, p_W, &mesh_object); d < best) {
    best = d;
    best_object = mesh_object;
  }
  if (object != nullptr) *object = best_object;
  return best;
}

namespace {

/// The segment of `t` nearest `p_W` (the vehicle flies straight between viewpoints), −1
/// for none.
std::int32_t nearestSegment(const planning::Trajectory* t, const Eigen::Vector3d& p_W) noexcept {
  if (t == nullptr || t->viewpointCount() < 2) return -1;
  std::int32_t best = 0;
  double best_d = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i + 1 < t->viewpointCount(); ++i) {
    const Eigen::Vector3d a = t->viewpoint(i).p_W, b = t->viewpoint(i + 1).p_W;
    const double len2 = (b - a).squaredNorm();
    const double u = len2 > 0.0 ? std::clamp((p_W - a).dot(b - a) / len2, 0.0, 1.0) : 0.0;
    if (const double d = (a + u * (b - a) - p_W).norm(); d < best_d) {
      best_d = d;
      best = static_cast<std::int32_t>(i);
    }
  }
  return best;
}

}  // namespace

bool CollisionMonitor::check(TimePoint stamp, const Eigen::Vector3d& p_W,
                             const Eigen::Vector3d& v_W) noexcept {
  std::uint32_t object = 0;
  std::int32_t part = -1;
  double d = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < scene_.primitives.size(); ++i) {
    if (!prim_bounds_[i].contains(p_W)) continue;
    const double di = signedDistance(scene_.primitives[i], p_W);
    if (di < d) {
      d = di;
      object = scene_.primitives[i].object;
      part = static_cast<std::int32_t>(scene_.primitives[i].part_index);
    }
  }
  if (!scene_.mesh_triangles.empty() && d >= radius_m_) {
    std::uint32_t mesh_object = 0;
    const double dm = meshDistance(scene_, p_W, &mesh_object);
    if (dm < d) {
      d = dm;
      object = mesh_object;
      part = -1;
    }
  }
  const bool contact = d < radius_m_;
  if (contact && (!in_contact_ || object != contact_object_)) {
    if (event_count_ < kMaxEvents) {
      CollisionEvent& e = events_[event_count_];
      e = CollisionEvent{};
      e.stamp = stamp;
      e.p_W = p_W;
      e.v_W = v_W;
      e.object = object;
      e.part = part;
      e.penetration_m = radius_m_ - d;
      e.plan = context_.plan;
      e.plan_t_s = context_.plan >= 0 ? toSeconds(stamp - context_.since) : 0.0;
      e.segment = nearestSegment(context_.trajectory, p_W);
      if (e.segment >= 0) {
        e.segment_from_W = context_.trajectory->viewpoint(static_cast<std::size_t>(e.segment)).p_W;
        e.segment_to_W = context_.trajectory->viewpoint(static_cast<std::size_t>(e.segment) + 1).p_W;
      }
    }
    ++event_count_;
    contact_object_ = object;
  }
  in_contact_ = contact;
  return contact;
}

}  // namespace snbv::sim
