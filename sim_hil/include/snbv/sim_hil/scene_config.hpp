#pragma once
/// A SIL scene file (config/scenes/*.yaml) as plain data: the room, the objects built
/// from primitives (and optional OBJ meshes), the start pose, the targets and, privileged
/// (harness only, never given to the onboard side), each target's ground-truth position
/// and region of interest. Schema in scene_schema.hpp; geometry built by scene.hpp.
///
/// Frames: W is ENU with its origin at the room's floor corner, so the room spans
/// [0, size_m.x] × [0, size_m.y] × [0, size_m.z]. Rotations are roll, pitch, yaw in
/// degrees, applied as R = Rz(yaw)·Ry(pitch)·Rx(roll).

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace snbv::sim {

enum class Shape : std::uint8_t {
  kBox,       ///< size_m: full edge lengths along the part's x, y, z
  kCylinder,  ///< radius_m, length_m along the part's z, centred on its origin
  kSphere,    ///< radius_m
  kCapsule,   ///< radius_m, length_m: distance between the two cap centres, along z
  kMesh,      ///< mesh: OBJ file relative to the scene file, scaled by `scale`
};

/// One primitive of an object, posed in the object's frame O.
struct PartConfig {
  Shape shape = Shape::kBox;
  std::array<double, 3> position_m{0.0, 0.0, 0.0};  ///< part origin in O [m]
  std::array<double, 3> rpy_deg{0.0, 0.0, 0.0};     ///< part orientation in O [deg]
  std::array<double, 3> size_m{0.0, 0.0, 0.0};      ///< box edge lengths [m]
  double radius_m = 0.0;                            ///< cylinder, sphere, capsule [m]
  double length_m = 0.0;                            ///< cylinder height, capsule segment [m]
  std::string mesh;                                 ///< OBJ path (mesh parts)
  double scale = 1.0;                               ///< mesh vertex scale
};

/// One object: a COCO class, an instance id and the parts it is made of.
struct ObjectConfig {
  std::string name = "object";                      ///< for people and logs, e.g. "chair_2"
  std::string class_name = "background";            ///< COCO class, or "background"
  int instance_id = 0;                              ///< 1..65534, unique; 0 only for background
  std::array<double, 3> position_m{0.0, 0.0, 0.0};  ///< origin of O in W [m]
  std::array<double, 3> rpy_deg{0.0, 0.0, 0.0};     ///< orientation of O in W [deg]
  std::vector<PartConfig> parts;
};

struct RoomConfig {
  std::array<double, 3> size_m{10.0, 10.0, 2.5};  ///< interior extent along x, y, z [m]
  double wall_thickness_m = 0.1;                  ///< walls, floor and ceiling lie outside the extent
  bool ceiling = true;                            ///< false leaves the room open at the top
};

struct StartConfig {
  std::array<double, 3> position_m{1.0, 1.0, 1.2};  ///< vehicle body origin in W [m]
  double yaw_deg = 0.0;                             ///< heading of the body x axis, CCW from W x
};

/// A target of the scene's mission. `class_name` is public (the mission names it); the
/// rest is privileged ground truth for the metrics.
struct TargetConfig {
  std::string class_name = "person";                ///< COCO class to find
  int instance_id = 1;                              ///< the object that is the target
  std::array<double, 3> position_m{0.0, 0.0, 0.0};  ///< ground-truth position p_tgt-k [m]
  double roi_margin_m = 0.5;  ///< ROI = target bounds grown by this: V_tgt-k ∪ V_sur-k [m]
};

struct SceneConfig {
  std::string name = "scene";
  std::string description;
  RoomConfig room;
  StartConfig start;
  std::vector<ObjectConfig> objects;
  std::vector<TargetConfig> targets;  ///< acquired in this order
};

}  // namespace snbv::sim
