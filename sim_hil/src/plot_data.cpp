#include "snbv/sim_hil/plot_data.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include "shapes.hpp"
#include "snbv/msgs/coco.hpp"

namespace snbv::sim {

namespace {

constexpr int kRoundSegments = 24;
constexpr double kTwoPi = 6.283185307179586;

double cross(const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

/// A horizontal circle of radius r around c, in W (x, y).
void addCircle(std::vector<Eigen::Vector2d>& out, const Eigen::Vector3d& c, double r) {
  for (int i = 0; i < kRoundSegments; ++i) {
    const double a = kTwoPi * i / kRoundSegments;
    out.emplace_back(c.x() + r * std::cos(a), c.y() + r * std::sin(a));
  }
}

/// A circle of radius r in the primitive's local xy plane at height z, posed in W.
void addLocalCircle(std::vector<Eigen::Vector2d>& out, const Eigen::Isometry3d& T_W_P, double r, double z) {
  for (int i = 0; i < kRoundSegments; ++i) {
    const double a = kTwoPi * i / kRoundSegments;
    const Eigen::Vector3d p = T_W_P * Eigen::Vector3d(r * std::cos(a), r * std::sin(a), z);
    out.emplace_back(p.x(), p.y());
  }
}

using Json = nlohmann::ordered_json;

Json vec3(const Eigen::Vector3d& v) {
  return Json::array({v.x(), v.y(), v.z()});
}

Json polygon(const std::vector<Eigen::Vector2d>& hull) {
  Json out = Json::array();
  for (const auto& p : hull) out.push_back(Json::array({p.x(), p.y()}));
  return out;
}

bool isFloorOrCeiling(const SceneObject& o) {
  return o.class_id == kBackgroundClass && (o.name == "floor" || o.name == "ceiling");
}
bool isWall(const SceneObject& o) {
  return o.class_id == kBackgroundClass && o.name.rfind("wall_", 0) == 0;
}

}  // namespace

std::vector<Eigen::Vector2d> convexHull(std::vector<Eigen::Vector2d> p) {
  std::sort(p.begin(), p.end(), [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  p.erase(std::unique(p.begin(), p.end()), p.end());
  if (p.size() < 3) return p;
  std::vector<Eigen::Vector2d> h(2 * p.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {  // lower hull
    while (k >= 2 && cross(h[k - 2], h[k - 1], p[i]) <= 0.0) --k;
    h[k++] = p[i];
  }
  for (std::size_t i = p.size() - 1, lower = k + 1; i > 0; --i) {  // upper hull
    while (k >= lower && cross(h[k - 2], h[k - 1], p[i - 1]) <= 0.0) --k;
    h[k++] = p[i - 1];
  }
  h.resize(k - 1);  // the last point repeats the first
  return h;
}

std::vector<Eigen::Vector2d> footprint(const ScenePrimitive& prim) {
  std::vector<Eigen::Vector2d> pts;
  const PartConfig& part = prim.part;
  switch (part.shape) {
    case Shape::kBox: {
      const Eigen::Vector3d h = 0.5 * Eigen::Vector3d(part.size_m[0], part.size_m[1], part.size_m[2]);
      for (int c = 0; c < 8; ++c) {
        const Eigen::Vector3d corner((c & 1) ? h.x() : -h.x(), (c & 2) ? h.y() : -h.y(),
                                     (c & 4) ? h.z() : -h.z());
        const Eigen::Vector3d p = prim.T_W_P * corner;
        pts.emplace_back(p.x(), p.y());
      }
      break;
    }
    case Shape::kCylinder:
      addLocalCircle(pts, prim.T_W_P, part.radius_m, -0.5 * part.length_m);
      addLocalCircle(pts, prim.T_W_P, part.radius_m, 0.5 * part.length_m);
      break;
    case Shape::kSphere: addCircle(pts, prim.T_W_P.translation(), part.radius_m); break;
    case Shape::kCapsule:
      addCircle(pts, prim.T_W_P * Eigen::Vector3d(0.0, 0.0, -0.5 * part.length_m), part.radius_m);
      addCircle(pts, prim.T_W_P * Eigen::Vector3d(0.0, 0.0, 0.5 * part.length_m), part.radius_m);
      break;
    case Shape::kMesh: break;
  }
  return convexHull(std::move(pts));
}

std::string sceneJson(const Scene& scene, std::span<const TargetTruth> targets, const CameraConfig& camera) {
  // Parts of each object: its primitives, and one hull over its mesh triangles.
  struct Part {
    double z_min, z_max;
    std::vector<Eigen::Vector2d> xy;
  };
  std::vector<std::vector<Part>> parts(scene.objects.size());
  for (const auto& prim : scene.primitives) {
    if (prim.object >= parts.size() || prim.part.shape == Shape::kMesh) continue;
    const Eigen::AlignedBox3d b = detail::primitiveBounds(prim.part, prim.T_W_P);
    parts[prim.object].push_back({b.min().z(), b.max().z(), footprint(prim)});
  }
  std::vector<std::vector<Eigen::Vector2d>> mesh_points(scene.objects.size());
  for (const std::uint32_t t : scene.mesh_triangles) {
    if (t >= scene.triangles.size() || t >= scene.triangle_object.size()) continue;
    const std::uint32_t o = scene.triangle_object[t];
    if (o >= mesh_points.size()) continue;
    for (const std::uint32_t v : scene.triangles[t]) {
      if (v < scene.vertices_W.size())
        mesh_points[o].emplace_back(scene.vertices_W[v].x(), scene.vertices_W[v].y());
    }
  }
  for (std::size_t o = 0; o < scene.objects.size(); ++o) {
    if (!mesh_points[o].empty()) {
      const auto& b = scene.objects[o].bounds_W;
      parts[o].push_back({b.min().z(), b.max().z(), convexHull(std::move(mesh_points[o]))});
    }
  }

  // nlohmann/json: keys in this order, strings escaped, NaN (none expected) as null.
  Json j;
  j["name"] = scene.name;
  j["room"] = {{"min", vec3(scene.room_W.min())}, {"max", vec3(scene.room_W.max())}};
  j["start"] = {{"p", vec3(scene.start_p_W)}, {"yaw_rad", scene.start_yaw_rad}};
  j["camera"] = {{"rgb_hfov_deg", camera.rgb_hfov_deg},
                 {"rgb_vfov_deg", camera.rgb_vfov_deg},
                 {"depth_hfov_deg", camera.depth_hfov_deg},
                 {"depth_vfov_deg", camera.depth_vfov_deg},
                 {"max_range_m", camera.max_range_m}};
  Json objects = Json::array();
  for (std::size_t o = 0; o < scene.objects.size(); ++o) {
    const SceneObject& obj = scene.objects[o];
    if (isFloorOrCeiling(obj) || parts[o].empty()) continue;
    Json object_parts = Json::array();
    for (const Part& part : parts[o]) {
      object_parts.push_back({{"z", Json::array({part.z_min, part.z_max})}, {"xy", polygon(part.xy)}});
    }
    objects.push_back({{"name", obj.name},
                       {"class", std::string(className(obj.class_id))},
                       {"instance", obj.instance_id},
                       {"shell", isWall(obj)},
                       {"z_min", obj.bounds_W.min().z()},
                       {"z_max", obj.bounds_W.max().z()},
                       {"parts", std::move(object_parts)}});
  }
  j["objects"] = std::move(objects);
  Json target_list = Json::array();
  for (const TargetTruth& t : targets) {
    const std::string object = t.object < scene.objects.size() ? scene.objects[t.object].name : std::string();
    target_list.push_back({{"class", std::string(className(t.class_id))},
                           {"instance", t.instance_id},
                           {"object", object},
                           {"p", vec3(t.p_W)},
                           {"roi_min", vec3(t.roi_W.min())},
                           {"roi_max", vec3(t.roi_W.max())}});
  }
  j["targets"] = std::move(target_list);
  return j.dump(-1, ' ', false, Json::error_handler_t::replace);
}

}  // namespace snbv::sim
