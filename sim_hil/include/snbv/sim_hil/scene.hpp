#pragma once
/// A scene built for simulation: the scene file's objects turned into posed primitives
/// (for exact inside/distance tests) and one triangle soup (for ray casting), with the
/// room's walls, floor and ceiling added as background objects.
///
/// The public part (room, start pose, target classes) may go to the onboard side; the
/// `truth` member is privileged and is read only by the harness's metrics.
/// Built once at start-up (allocates); read-only afterwards, safe to share across threads.

#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "snbv/common/status.hpp"
#include "snbv/msgs/coco.hpp"
#include "snbv/sim_hil/scene_config.hpp"

namespace snbv::sim {

struct SceneObject {
  std::string name;
  ClassId class_id = kBackgroundClass;
  std::uint16_t instance_id = 0;  ///< 0: background (walls, rubble, tools)
  Eigen::AlignedBox3d bounds_W;   ///< world bounds of its triangles [m]
};

/// One primitive posed in W (mesh parts have none: they only have triangles).
struct ScenePrimitive {
  PartConfig part;  ///< shape and dimensions (position/rpy already in T_W_P)
  Eigen::Isometry3d T_W_P = Eigen::Isometry3d::Identity();
  std::uint32_t object = 0;      ///< index into Scene::objects
  std::uint32_t part_index = 0;  ///< index into the object's parts (ObjectConfig::parts; 0 for the room)
};

/// Privileged ground truth of one target.
struct TargetTruth {
  ClassId class_id = kBackgroundClass;
  std::uint16_t instance_id = 0;
  std::uint32_t object = 0;                       ///< index into Scene::objects
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();  ///< p_tgt-k [m]
  Eigen::AlignedBox3d roi_W;  ///< ROI: target bounds grown by the margin, clipped to the room
};

struct Scene {
  std::string name;
  std::string description;
  Eigen::AlignedBox3d room_W;  ///< interior of the room [m]
  Eigen::Vector3d start_p_W = Eigen::Vector3d::Zero();
  double start_yaw_rad = 0.0;
  std::vector<ClassId> target_classes;  ///< public: what the mission searches for, in order

  std::vector<SceneObject> objects;
  std::vector<ScenePrimitive> primitives;
  std::vector<Eigen::Vector3f> vertices_W;              ///< [m]
  std::vector<std::array<std::uint32_t, 3>> triangles;  ///< CCW seen from outside
  std::vector<std::uint32_t> triangle_object;           ///< index into objects, per triangle
  std::vector<std::uint32_t> mesh_triangles;  ///< triangles of mesh parts (no primitive covers them)

  std::vector<TargetTruth> truth;  ///< privileged: never handed to the onboard side

  /// The room shell: walls, floor and ceiling are objects [0, room_shell_objects). Seen from
  /// inside room_W its first surface is always the inner face of room_W, so a ray caster may
  /// intersect that box analytically. Object per inner face, in the order −x (west), +x (east),
  /// −y (south), +y (north), −z (floor), +z (ceiling); kNoObject where the room is open.
  static constexpr std::uint32_t kNoObject = 0xFFFFFFFFu;
  std::uint32_t room_shell_objects = 0;
  std::array<std::uint32_t, 6> room_face_object{kNoObject, kNoObject, kNoObject,
                                                kNoObject, kNoObject, kNoObject};
};

/// Tessellation of curved primitives for ray casting (boxes are exact).
struct TessellationConfig {
  int segments = 24;  ///< around the axis of cylinders, spheres, capsules
  int rings = 12;     ///< pole to pole on spheres (half on each capsule cap)
};

/// Builds `config` into geometry. Mesh paths are relative to `base_dir`.
/// Fails with a message (missing or malformed OBJ, degenerate geometry). Start-up only.
[[nodiscard]] Result<Scene, std::string> buildScene(const SceneConfig& config, const std::string& base_dir,
                                                    const TessellationConfig& tess = {});

/// Loads and validates a scene file with the strict loader, then builds it.
/// The message names file, line and key on a config error.
[[nodiscard]] Result<Scene, std::string> loadScene(const std::string& path,
                                                   const TessellationConfig& tess = {});

/// Path of a named scene under a scenes directory: `<dir>/<name>.yaml`.
[[nodiscard]] std::string scenePath(const std::string& scenes_dir, const std::string& name);

/// Signed distance [m] from p_W to primitive `prim` (negative inside). Exact for boxes,
/// cylinders, spheres and capsules.
[[nodiscard]] double signedDistance(const ScenePrimitive& prim, const Eigen::Vector3d& p_W) noexcept;

}  // namespace snbv::sim
