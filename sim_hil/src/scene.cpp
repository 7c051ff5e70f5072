#include "snbv/sim_hil/scene.hpp"

#include <cmath>
#include <cstring>
#include <filesystem>
#include <sstream>

#include "shapes.hpp"
#include "snbv/common/bounded_file.hpp"
#include "snbv/config/loader.hpp"
#include "snbv/sim_hil/scene_schema.hpp"

namespace snbv::sim {

namespace {

constexpr double kPi = 3.14159265358979323846;

class SoupBuilder {
 public:
  SoupBuilder(Scene& scene, std::uint32_t object) : scene_(scene), object_(object) {}

  std::uint32_t vertex(const Eigen::Isometry3d& T, const Eigen::Vector3d& p_local) {
    const Eigen::Vector3d p = T * p_local;
    scene_.vertices_W.emplace_back(p.cast<float>());
    scene_.objects[object_].bounds_W.extend(p);
    return static_cast<std::uint32_t>(scene_.vertices_W.size() - 1);
  }
  void triangle(std::uint32_t a, std::uint32_t b, std::uint32_t c) {
    scene_.triangles.push_back({a, b, c});
    scene_.triangle_object.push_back(object_);
  }

  void box(const Eigen::Isometry3d& T, const Eigen::Vector3d& h) {
    std::uint32_t v[8];
    for (int i = 0; i < 8; ++i) {
      v[i] = vertex(T, {(i & 1) ? h.x() : -h.x(), (i & 2) ? h.y() : -h.y(), (i & 4) ? h.z() : -h.z()});
    }
    // Faces CCW seen from outside: -x, +x, -y, +y, -z, +z.
    const int faces[6][4] = {{0, 4, 6, 2}, {1, 3, 7, 5}, {0, 1, 5, 4},
                             {2, 6, 7, 3}, {0, 2, 3, 1}, {4, 5, 7, 6}};
    for (const auto& f : faces) {
      triangle(v[f[0]], v[f[1]], v[f[2]]);
      triangle(v[f[0]], v[f[2]], v[f[3]]);
    }
  }

  // A surface of revolution about z: rings of (radius, z) from bottom to top, closed by a
  // fan to a centre point on the axis at each end (z_bottom, z_top): flat caps for a
  // cylinder, the poles for spheres and capsules.
  void revolve(const Eigen::Isometry3d& T, const std::vector<Eigen::Vector2d>& profile, double z_bottom,
               double z_top, int segments) {
    const auto n = static_cast<std::uint32_t>(segments);
    std::vector<std::uint32_t> ring_start;
    for (const auto& rz : profile) {
      ring_start.push_back(static_cast<std::uint32_t>(scene_.vertices_W.size()));
      for (std::uint32_t s = 0; s < n; ++s) {
        const double a = 2.0 * kPi * s / n;
        vertex(T, {rz.x() * std::cos(a), rz.x() * std::sin(a), rz.y()});
      }
    }
    for (std::size_t r = 0; r + 1 < profile.size(); ++r) {
      for (std::uint32_t s = 0; s < n; ++s) {
        const std::uint32_t a = ring_start[r] + s, b = ring_start[r] + (s + 1) % n;
        const std::uint32_t c = ring_start[r + 1] + (s + 1) % n, d = ring_start[r + 1] + s;
        triangle(a, b, c);
        triangle(a, c, d);
      }
    }
    const std::uint32_t bottom = vertex(T, {0.0, 0.0, z_bottom});
    const std::uint32_t top = vertex(T, {0.0, 0.0, z_top});
    for (std::uint32_t s = 0; s < n; ++s) {
      triangle(bottom, ring_start.front() + (s + 1) % n, ring_start.front() + s);
      triangle(top, ring_start.back() + s, ring_start.back() + (s + 1) % n);
    }
  }

 private:
  Scene& scene_;
  std::uint32_t object_;
};

std::vector<Eigen::Vector2d> capProfile(double r, double z0, double z1, int rings) {
  // Bottom hemisphere centred at z0, top at z1 (z0 == z1: a sphere).
  std::vector<Eigen::Vector2d> p;
  const int half = std::max(2, rings / 2);
  for (int i = 1; i <= half; ++i) {  // from the south pole (excluded) up to the equator
    const double a = -0.5 * kPi + 0.5 * kPi * i / half;
    p.emplace_back(r * std::cos(a), z0 + r * std::sin(a));
  }
  for (int i = (z1 > z0 ? 0 : 1); i < half; ++i) {  // equator of the top cap up to the pole (excluded)
    const double a = 0.5 * kPi * i / half;
    p.emplace_back(r * std::cos(a), z1 + r * std::sin(a));
  }
  return p;
}

/// The OBJ file of a mesh part: relative to the scene folder and inside it (no absolute
/// path, no "..", no symbolic link out of it), so a scene file can only read its own meshes.
Result<std::string, std::string> meshPath(const std::string& base_dir, const std::string& mesh) {
  const std::filesystem::path rel(mesh);
  const std::filesystem::path norm = rel.lexically_normal();
  if (rel.is_absolute() || norm.empty() || *norm.begin() == "..") {
    return Err{"mesh '" + mesh + "' is not inside the scene folder (a relative path without '..')"};
  }
  const std::filesystem::path base =
      base_dir.empty() ? std::filesystem::path(".") : std::filesystem::path(base_dir);
  std::error_code ec;
  const std::filesystem::path real_base = std::filesystem::weakly_canonical(base, ec);
  const std::filesystem::path real = std::filesystem::weakly_canonical(base / norm, ec);
  const std::filesystem::path inside = real.lexically_relative(real_base);
  if (ec || inside.empty() || *inside.begin() == "..") {
    return Err{"mesh '" + mesh + "' leads out of the scene folder"};
  }
  return (base / norm).string();
}

Result<bool, std::string> loadObj(const std::string& path, const Eigen::Isometry3d& T, double scale,
                                  SoupBuilder& out, Scene& scene) {
  auto text = readBoundedFile(path, kMaxMeshFileBytes);
  if (!text) {
    const FileError& e = text.error();
    return Err{e.cannot_open ? "cannot open mesh '" + path + "' (" + std::strerror(e.error_number) + ")"
                             : "mesh '" + path + "' " + e.problem};
  }
  std::istringstream in(std::move(text).value());
  std::vector<std::uint32_t> ids;
  std::string line;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    std::istringstream ls(line);
    std::string tag;
    ls >> tag;
    if (tag == "v") {
      double x = 0, y = 0, z = 0;
      if (!(ls >> x >> y >> z) || !std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z)) {
        return Err{path + ":" + std::to_string(line_no) + ": malformed vertex"};
      }
      ids.push_back(out.vertex(T, scale * Eigen::Vector3d(x, y, z)));
    } else if (tag == "f") {
      std::vector<std::uint32_t> face;
      std::string item;
      while (ls >> item) {
        long idx = 0;
        try {
          idx = std::stol(item.substr(0, item.find('/')));
        } catch (...) {
          return Err{path + ":" + std::to_string(line_no) + ": malformed face index '" + item + "'"};
        }
        const long n = static_cast<long>(ids.size());
        const long k = idx < 0 ? n + idx : idx - 1;
        if (k < 0 || k >= n) return Err{path + ":" + std::to_string(line_no) + ": face index out of range"};
        face.push_back(ids[static_cast<std::size_t>(k)]);
      }
      if (face.size() < 3) return Err{path + ":" + std::to_string(line_no) + ": a face needs 3 vertices"};
      for (std::size_t i = 1; i + 1 < face.size(); ++i) out.triangle(face[0], face[i], face[i + 1]);
    }
  }
  (void)scene;
  return true;
}

std::uint32_t addObject(Scene& scene, std::string name, ClassId cls, std::uint16_t instance) {
  scene.objects.push_back({std::move(name), cls, instance, Eigen::AlignedBox3d()});
  return static_cast<std::uint32_t>(scene.objects.size() - 1);
}

void addBoxPrimitive(Scene& scene, std::uint32_t object, const Eigen::Vector3d& lo,
                     const Eigen::Vector3d& hi) {
  ScenePrimitive p;
  p.part.shape = Shape::kBox;
  const Eigen::Vector3d size = hi - lo;
  p.part.size_m = {size.x(), size.y(), size.z()};
  p.T_W_P.translation() = 0.5 * (lo + hi);
  p.object = object;
  SoupBuilder(scene, object).box(p.T_W_P, 0.5 * size);
  scene.primitives.push_back(p);
}

void addRoom(Scene& scene, const RoomConfig& room) {
  const Eigen::Vector3d s(room.size_m[0], room.size_m[1], room.size_m[2]);
  const double t = room.wall_thickness_m;
  const Eigen::Vector3d T = Eigen::Vector3d::Constant(t);
  // The floor and ceiling span the walls' thickness and the walls span the room's height, so
  // each inner face of the room box belongs to one object (Scene::room_face_object).
  auto& face = scene.room_face_object;
  face[4] = addObject(scene, "floor", kBackgroundClass, 0);
  addBoxPrimitive(scene, face[4], Eigen::Vector3d(-t, -t, -t), Eigen::Vector3d(s.x() + t, s.y() + t, 0.0));
  if (room.ceiling) {
    face[5] = addObject(scene, "ceiling", kBackgroundClass, 0);
    addBoxPrimitive(scene, face[5], Eigen::Vector3d(-t, -t, s.z()), s + T);
  }
  face[0] = addObject(scene, "wall_west", kBackgroundClass, 0);
  addBoxPrimitive(scene, face[0], Eigen::Vector3d(-t, -t, 0.0), Eigen::Vector3d(0.0, s.y() + t, s.z()));
  face[1] = addObject(scene, "wall_east", kBackgroundClass, 0);
  addBoxPrimitive(scene, face[1], Eigen::Vector3d(s.x(), -t, 0.0),
                  Eigen::Vector3d(s.x() + t, s.y() + t, s.z()));
  face[2] = addObject(scene, "wall_south", kBackgroundClass, 0);
  addBoxPrimitive(scene, face[2], Eigen::Vector3d(0.0, -t, 0.0), Eigen::Vector3d(s.x(), 0.0, s.z()));
  face[3] = addObject(scene, "wall_north", kBackgroundClass, 0);
  addBoxPrimitive(scene, face[3], Eigen::Vector3d(0.0, s.y(), 0.0), Eigen::Vector3d(s.x(), s.y() + t, s.z()));
  scene.room_shell_objects = static_cast<std::uint32_t>(scene.objects.size());
}

}  // namespace

double signedDistance(const ScenePrimitive& prim, const Eigen::Vector3d& p_W) noexcept {
  return detail::signedDistanceLocal(prim.part, prim.T_W_P.inverse() * p_W);
}

std::string scenePath(const std::string& scenes_dir, const std::string& name) {
  return (std::filesystem::path(scenes_dir) / (name + ".yaml")).string();
}

Result<Scene, std::string> buildScene(const SceneConfig& config, const std::string& base_dir,
                                      const TessellationConfig& tess) {
  if (tess.segments < 3 || tess.rings < 2) return Err{std::string("tessellation too coarse")};
  Scene scene;
  scene.name = config.name;
  scene.description = config.description;
  scene.room_W = Eigen::AlignedBox3d(
      Eigen::Vector3d::Zero(),
      Eigen::Vector3d(config.room.size_m[0], config.room.size_m[1], config.room.size_m[2]));
  scene.start_p_W =
      Eigen::Vector3d(config.start.position_m[0], config.start.position_m[1], config.start.position_m[2]);
  scene.start_yaw_rad = config.start.yaw_deg * detail::kDegToRad;
  addRoom(scene, config.room);

  for (const auto& o : config.objects) {
    const auto cls = classId(o.class_name);
    if (!cls) return Err{"object '" + o.name + "': unknown class '" + o.class_name + "'"};
    const std::uint32_t index = addObject(scene, o.name, *cls, static_cast<std::uint16_t>(o.instance_id));
    SoupBuilder soup(scene, index);
    const Eigen::Isometry3d T_W_O = detail::poseOf(o.position_m, o.rpy_deg);
    for (std::size_t part_index = 0; part_index < o.parts.size(); ++part_index) {
      const PartConfig& part = o.parts[part_index];
      const Eigen::Isometry3d T_W_P = T_W_O * detail::poseOf(part.position_m, part.rpy_deg);
      switch (part.shape) {
        case Shape::kBox: soup.box(T_W_P, detail::localHalfExtents(part)); break;
        case Shape::kCylinder: {
          const double h = 0.5 * part.length_m, r = part.radius_m;
          soup.revolve(T_W_P, {{r, -h}, {r, h}}, -h, h, tess.segments);
          break;
        }
        case Shape::kSphere:
          soup.revolve(T_W_P, capProfile(part.radius_m, 0.0, 0.0, tess.rings), -part.radius_m, part.radius_m,
                       tess.segments);
          break;
        case Shape::kCapsule: {
          const double h = 0.5 * part.length_m;
          soup.revolve(T_W_P, capProfile(part.radius_m, -h, h, tess.rings), -h - part.radius_m,
                       h + part.radius_m, tess.segments);
          break;
        }
        case Shape::kMesh: {
          const auto path = meshPath(base_dir, part.mesh);
          if (!path) return Err{"object '" + o.name + "': " + path.error()};
          const auto first = static_cast<std::uint32_t>(scene.triangles.size());
          auto r = loadObj(path.value(), T_W_P, part.scale, soup, scene);
          if (!r) return Err{"object '" + o.name + "': " + r.error()};
          for (auto t = first; t < scene.triangles.size(); ++t) scene.mesh_triangles.push_back(t);
          break;
        }
      }
      if (part.shape != Shape::kMesh) {
        ScenePrimitive prim;
        prim.part = part;
        prim.part_index = static_cast<std::uint32_t>(part_index);
        prim.T_W_P = T_W_P;
        prim.object = index;
        scene.primitives.push_back(prim);
      }
    }
    if (scene.objects[index].bounds_W.isEmpty()) return Err{"object '" + o.name + "' has no geometry"};
  }

  // A start inside an obstacle (or the target) collides at t = 0: refused here, so that
  // --check refuses it. Primitives only: a mesh has no inside to test.
  for (const auto& prim : scene.primitives) {
    if (signedDistance(prim, scene.start_p_W) <= 0.0) {
      std::ostringstream where;
      where << "start position (" << scene.start_p_W.x() << ", " << scene.start_p_W.y() << ", "
            << scene.start_p_W.z() << ") m is inside object '" << scene.objects[prim.object].name << "'";
      return Err{where.str()};
    }
  }

  for (const auto& t : config.targets) {
    TargetTruth truth;
    truth.class_id = classId(t.class_name).value_or(kBackgroundClass);
    truth.instance_id = static_cast<std::uint16_t>(t.instance_id);
    bool found = false;
    for (std::uint32_t i = 0; i < scene.objects.size(); ++i) {
      if (scene.objects[i].instance_id == truth.instance_id) {
        truth.object = i;
        found = true;
      }
    }
    if (!found) return Err{"target instance " + std::to_string(t.instance_id) + " is not in the scene"};
    truth.p_W = Eigen::Vector3d(t.position_m[0], t.position_m[1], t.position_m[2]);
    Eigen::AlignedBox3d roi = scene.objects[truth.object].bounds_W;
    roi.min() -= Eigen::Vector3d::Constant(t.roi_margin_m);
    roi.max() += Eigen::Vector3d::Constant(t.roi_margin_m);
    truth.roi_W = roi.intersection(scene.room_W);
    scene.target_classes.push_back(truth.class_id);
    scene.truth.push_back(truth);
  }
  return scene;
}

Result<Scene, std::string> loadScene(const std::string& path, const TessellationConfig& tess) {
  auto config = config::loadFile(path, sceneSchema());
  if (!config) return Err{config.error().message()};
  auto scene = buildScene(config.value(), std::filesystem::path(path).parent_path().string(), tess);
  if (!scene) return Err{path + ": " + scene.error()};
  return scene;
}

}  // namespace snbv::sim
