#include "snbv/sim_hil/scene_schema.hpp"

#include <set>

#include "shapes.hpp"
#include "snbv/msgs/coco.hpp"

namespace snbv::sim {

namespace {

std::vector<std::string> allClassNames() {
  std::vector<std::string> names;
  for (const auto name : classNames()) names.emplace_back(name);
  return names;
}

const config::TypedSection<PartConfig>& partSchema() {
  static const auto schema = [] {
    config::TypedSection<PartConfig> s("part", "One primitive of an object, posed in the object's frame");
    s.addChoice("shape", &PartConfig::shape,
                {{"box", Shape::kBox},
                 {"cylinder", Shape::kCylinder},
                 {"sphere", Shape::kSphere},
                 {"capsule", Shape::kCapsule},
                 {"mesh", Shape::kMesh}})
        .doc("Primitive kind");
    s.add("position_m", &PartConfig::position_m)
        .range(-100.0, 100.0)
        .unit("m")
        .doc("Part origin in the object frame");
    s.add("rpy_deg", &PartConfig::rpy_deg)
        .range(-360.0, 360.0)
        .unit("deg")
        .doc("Roll, pitch, yaw of the part in the object frame (R = Rz·Ry·Rx)");
    s.add("size_m", &PartConfig::size_m).range(0.0, 100.0).unit("m").doc("Box: edge lengths along x, y, z");
    s.add("radius_m", &PartConfig::radius_m)
        .range(0.0, 50.0)
        .unit("m")
        .doc("Cylinder, sphere, capsule radius");
    s.add("length_m", &PartConfig::length_m)
        .range(0.0, 100.0)
        .unit("m")
        .doc("Cylinder height; capsule distance between cap centres (along z)");
    s.add("mesh", &PartConfig::mesh).items(0, 255).doc("Mesh part: OBJ file relative to the scene file");
    s.add("scale", &PartConfig::scale).range(1e-4, 1e4).doc("Mesh part: vertex scale");
    s.addCheck(
        "shape",
        "box: size_m > 0; cylinder: radius_m, length_m > 0; sphere, capsule: radius_m > 0; mesh: a file",
        [](const PartConfig& p) -> std::string {
          switch (p.shape) {
            case Shape::kBox:
              return p.size_m[0] > 0 && p.size_m[1] > 0 && p.size_m[2] > 0 ? "" : "a box needs size_m > 0";
            case Shape::kCylinder:
              return p.radius_m > 0 && p.length_m > 0 ? "" : "a cylinder needs radius_m and length_m > 0";
            case Shape::kSphere:
            case Shape::kCapsule: return p.radius_m > 0 ? "" : "a sphere or capsule needs radius_m > 0";
            case Shape::kMesh: return p.mesh.empty() ? "a mesh part needs mesh: FILE.obj" : "";
          }
          return "";
        });
    return s;
  }();
  return schema;
}

const config::TypedSection<ObjectConfig>& objectSchema() {
  static const auto schema = [] {
    config::TypedSection<ObjectConfig> s("object", "An object: COCO class, instance id, parts");
    s.add("name", &ObjectConfig::name).items(1, 64).doc("Object name, for people and logs");
    s.add("class", &ObjectConfig::class_name).oneOf(allClassNames()).doc("COCO class name, or background");
    s.add("instance_id", &ObjectConfig::instance_id)
        .range(0, 65534)
        .doc("Instance id, unique in the scene; 0 only for background");
    s.add("position_m", &ObjectConfig::position_m).range(-1000.0, 1000.0).unit("m").doc("Object origin in W");
    s.add("rpy_deg", &ObjectConfig::rpy_deg)
        .range(-360.0, 360.0)
        .unit("deg")
        .doc("Roll, pitch, yaw of the object in W (R = Rz·Ry·Rx)");
    s.addSectionList("parts", &ObjectConfig::parts, partSchema()).items(1, 256);
    s.addCheck("instance_id", "instance_id >= 1 for a COCO class, 0 for background",
               [](const ObjectConfig& o) {
                 const bool background = o.class_name == "background";
                 if (!background && o.instance_id == 0)
                   return std::string("an object of a COCO class needs instance_id >= 1");
                 return std::string();
               });
    return s;
  }();
  return schema;
}

const config::TypedSection<RoomConfig>& roomSchema() {
  static const auto schema = [] {
    config::TypedSection<RoomConfig> s("room",
                                       "Room interior; walls, floor and ceiling surround it (background)");
    s.add("size_m", &RoomConfig::size_m)
        .range(1.0, 200.0)
        .unit("m")
        .doc("Interior extent along x, y, z from the origin");
    s.add("wall_thickness_m", &RoomConfig::wall_thickness_m)
        .range(0.01, 2.0)
        .unit("m")
        .doc("Thickness of walls, floor and ceiling");
    s.add("ceiling", &RoomConfig::ceiling).doc("Whether the room has a ceiling");
    return s;
  }();
  return schema;
}

const config::TypedSection<StartConfig>& startSchema() {
  static const auto schema = [] {
    config::TypedSection<StartConfig> s("start", "Vehicle start pose (no target in view)");
    s.add("position_m", &StartConfig::position_m).range(-1000.0, 1000.0).unit("m").doc("Body origin in W");
    s.add("yaw_deg", &StartConfig::yaw_deg).range(-360.0, 360.0).unit("deg").doc("Heading, CCW from W x");
    return s;
  }();
  return schema;
}

const config::TypedSection<TargetConfig>& targetSchema() {
  static const auto schema = [] {
    config::TypedSection<TargetConfig> s("target", "A mission target and its privileged ground truth");
    s.add("class", &TargetConfig::class_name).oneOf(allClassNames()).doc("COCO class of the target");
    s.add("instance_id", &TargetConfig::instance_id).range(1, 65534).doc("Instance id of the target object");
    s.add("position_m", &TargetConfig::position_m)
        .range(-1000.0, 1000.0)
        .unit("m")
        .doc("Privileged: ground-truth target position p_tgt-k (eq. 9)");
    s.add("roi_margin_m", &TargetConfig::roi_margin_m)
        .range(0.0, 10.0)
        .unit("m")
        .doc("Privileged: ROI = target bounds grown by this margin (target + nearest surroundings)");
    return s;
  }();
  return schema;
}

const ObjectConfig* findInstance(const SceneConfig& s, int id) {
  for (const auto& o : s.objects) {
    if (o.instance_id == id) return &o;
  }
  return nullptr;
}

/// Bounds of an object's primitives (mesh parts excluded: their extent needs the file).
Eigen::AlignedBox3d objectBounds(const ObjectConfig& o) {
  const Eigen::Isometry3d T_W_O = detail::poseOf(o.position_m, o.rpy_deg);
  Eigen::AlignedBox3d box;
  for (const auto& p : o.parts) {
    if (p.shape == Shape::kMesh) continue;
    box.extend(detail::primitiveBounds(p, T_W_O * detail::poseOf(p.position_m, p.rpy_deg)));
  }
  return box;
}

}  // namespace

const config::TypedSection<SceneConfig>& sceneSchema() {
  static const auto schema = [] {
    config::TypedSection<SceneConfig> s("scene", "A SIL scene: room, objects, start pose, targets");
    s.add("name", &SceneConfig::name).items(1, 64).doc("Scene name (the file's base name)");
    s.add("description", &SceneConfig::description).items(0, 1024).doc("What the scene shows");
    s.addSection("room", &SceneConfig::room, roomSchema());
    s.addSection("start", &SceneConfig::start, startSchema());
    s.addSectionList("objects", &SceneConfig::objects, objectSchema()).items(0, 4096);
    s.addSectionList("targets", &SceneConfig::targets, targetSchema()).items(0, 16);
    s.addCheck("objects", "instance ids unique among objects (0 may repeat)", [](const SceneConfig& c) {
      std::set<int> seen;
      for (const auto& o : c.objects) {
        if (o.instance_id != 0 && !seen.insert(o.instance_id).second) {
          return "instance_id " + std::to_string(o.instance_id) + " is used twice ('" + o.name + "')";
        }
      }
      return std::string();
    });
    s.addCheck("objects", "every object's primitives inside the room (5 cm tolerance)",
               [](const SceneConfig& c) {
                 const Eigen::AlignedBox3d room(
                     Eigen::Vector3d::Constant(-0.05),
                     Eigen::Vector3d(c.room.size_m[0], c.room.size_m[1], c.room.size_m[2]) +
                         Eigen::Vector3d::Constant(0.05));
                 for (const auto& o : c.objects) {
                   const Eigen::AlignedBox3d b = objectBounds(o);
                   if (!b.isEmpty() && !room.contains(b))
                     return "object '" + o.name + "' reaches outside the room";
                 }
                 return std::string();
               });
    s.addCheck("start", "start position inside the room", [](const SceneConfig& c) {
      for (int i = 0; i < 3; ++i) {
        const auto k = static_cast<std::size_t>(i);
        if (c.start.position_m[k] <= 0.0 || c.start.position_m[k] >= c.room.size_m[k]) {
          return std::string("start position is outside the room");
        }
      }
      return std::string();
    });
    s.addCheck("targets", "each target names an object of its class and lies within its bounds",
               [](const SceneConfig& c) {
                 for (const auto& t : c.targets) {
                   const ObjectConfig* o = findInstance(c, t.instance_id);
                   if (o == nullptr) return "no object has instance_id " + std::to_string(t.instance_id);
                   if (o->class_name != t.class_name) {
                     return "instance " + std::to_string(t.instance_id) + " ('" + o->name + "') is a " +
                            o->class_name + ", not a " + t.class_name;
                   }
                   Eigen::AlignedBox3d b = objectBounds(*o);
                   if (!b.isEmpty()) {
                     b.min() -= Eigen::Vector3d::Constant(0.05);
                     b.max() += Eigen::Vector3d::Constant(0.05);
                     if (!b.contains(Eigen::Vector3d(t.position_m[0], t.position_m[1], t.position_m[2]))) {
                       return "the ground-truth position of '" + o->name + "' lies outside its bounds";
                     }
                   }
                 }
                 return std::string();
               });
    return s;
  }();
  return schema;
}

}  // namespace snbv::sim
