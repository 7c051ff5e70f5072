#pragma once
// Test support (not flight code): an analytic ray caster for scenes of axis-aligned boxes
// and vertical cylinders inside a room, rendering depth and label images of a pinhole
// camera. Used by the mapping tests and the mapping benchmark.

#include <Eigen/Geometry>
#include <cstdint>
#include <vector>

#include "snbv/msgs/frames.hpp"

namespace snbv::mapping::testing {

struct SceneBox {
  Eigen::Vector3d min_W;
  Eigen::Vector3d max_W;
  std::uint16_t instance = 0;
  ClassId class_id = kBackgroundClass;
};

struct SceneCylinder {  // axis along W's z
  Eigen::Vector2d center_xy;
  double radius_m = 0.2;
  double z_min_m = 0.0;
  double z_max_m = 1.0;
  std::uint16_t instance = 0;
  ClassId class_id = kBackgroundClass;
};

struct Scene {
  Eigen::Vector3d room_min_W = Eigen::Vector3d::Zero();  // the room's inner walls (seen from inside)
  Eigen::Vector3d room_max_W = Eigen::Vector3d(10.0, 10.0, 2.5);
  bool has_room = true;
  std::vector<SceneBox> boxes;
  std::vector<SceneCylinder> cylinders;

  /// Nearest hit along a ray (unit dir) in W: distance, or +inf; instance/class of the hit.
  [[nodiscard]] double cast(const Eigen::Vector3d& origin_W, const Eigen::Vector3d& dir_W,
                            std::uint16_t* instance, ClassId* class_id) const;
  /// True if p_W lies inside a solid (box, cylinder) or outside the room.
  [[nodiscard]] bool insideSolid(const Eigen::Vector3d& p_W) const;
};

/// The furnished 10 × 10 × 2.5 m room of the benchmark: table, chairs, couch, shelves,
/// a refrigerator, a person (cylinder), pillars.
Scene furnishedRoom();

/// RealSense-D435-like depth intrinsics: 87° × 58° FOV at width × height.
PinholeIntrinsics d435Intrinsics(int width_px, int height_px);

/// Camera pose at position p_W looking along yaw (rad, about W's z) and pitch (rad, + up).
Eigen::Isometry3d cameraPose(const Eigen::Vector3d& p_W, double yaw_rad, double pitch_rad = 0.0);

/// `count` poses along a closed path inside the furnished room (a loop at 1.2–1.6 m height,
/// looking around).
std::vector<Eigen::Isometry3d> roomPath(int count);

/// A rendered frame owning its buffers; depth()/labels() give the msgs views.
struct RenderedFrame {
  PinholeIntrinsics intrinsics;
  Eigen::Isometry3d T_W_C = Eigen::Isometry3d::Identity();
  std::vector<float> depth_m;
  std::vector<std::uint16_t> instance;
  std::vector<ClassId> class_id;
  [[nodiscard]] DepthImage depth() const;
  [[nodiscard]] LabelImage labels() const;
};

/// Renders z-depth (0 where nothing is hit within max_range_m... no: the true depth, also
/// beyond max range; +inf where nothing is hit) and labels. Pixels outside the RGB
/// frustum (rgb_hfov × rgb_vfov, centred, same optical centre) get kNotSeenByRgb.
RenderedFrame render(const Scene& scene, const PinholeIntrinsics& k, const Eigen::Isometry3d& T_W_C,
                     double rgb_hfov_deg = 68.0, double rgb_vfov_deg = 42.0);

}  // namespace snbv::mapping::testing
