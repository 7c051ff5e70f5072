#pragma once
// Test support (not flight code): an analytic ray caster over synthetic scenes (planes,
// axis-aligned boxes and vertical cylinders, optionally inside a room seen from within),
// rendering depth and label images of a pinhole camera. Used by the mapping and
// perception tests and benchmarks.

#include <Eigen/Geometry>
#include <cstdint>
#include <limits>
#include <vector>

#include "snbv/msgs/frames.hpp"

namespace snbv::testing {

/// An infinite plane: the points x with normal_W·x = offset_m.
struct ScenePlane {
  Eigen::Vector3d normal_W;  // unit
  double offset_m = 0.0;
  std::uint16_t instance = 0;
  ClassId class_id = kBackgroundClass;
};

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

/// The nearest surface along a ray.
struct SceneHit {
  double t = std::numeric_limits<double>::infinity();  ///< in units of the ray direction's length; +inf: none
  std::uint16_t instance = 0;                          ///< the primitive's (0 for the room)
  ClassId class_id = kBackgroundClass;
  [[nodiscard]] bool hit() const { return t < std::numeric_limits<double>::infinity(); }
};

struct Scene {
  Eigen::Vector3d room_min_W = Eigen::Vector3d::Zero();  // the room's inner walls (seen from inside)
  Eigen::Vector3d room_max_W = Eigen::Vector3d(10.0, 10.0, 2.5);
  bool has_room = true;
  std::vector<ScenePlane> planes;
  std::vector<SceneBox> boxes;
  std::vector<SceneCylinder> cylinders;

  /// Nearest hit along the ray origin_W + t·dir_W, t > 0 (dir_W need not be unit).
  [[nodiscard]] SceneHit cast(const Eigen::Vector3d& origin_W, const Eigen::Vector3d& dir_W) const;
  /// True if p_W lies inside a solid (box, cylinder) or outside the room.
  [[nodiscard]] bool insideSolid(const Eigen::Vector3d& p_W) const;
};

/// The furnished 10 × 10 × 2.5 m room of the mapping benchmark: table, chairs, couch,
/// shelves, a refrigerator, a person (cylinder), pillars.
Scene furnishedRoom();

/// Intrinsics of a pinhole camera with the given fields of view; pixel (0, 0) centred on
/// the first pixel, so the optical axis passes through ((w−1)/2, (h−1)/2).
PinholeIntrinsics intrinsicsFromFov(int width_px, int height_px, double hfov_deg, double vfov_deg);

/// RealSense-D435-like depth intrinsics: 87° × 58° FOV at width × height.
PinholeIntrinsics d435Intrinsics(int width_px, int height_px);

/// Camera pose looking from `eye_W` at `target_W` (optical z forward, y down; world z up).
Eigen::Isometry3d lookAt(const Eigen::Vector3d& eye_W, const Eigen::Vector3d& target_W);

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

/// RGB field of view that labels every pixel (see render()).
inline constexpr double kLabelEveryPixel = 180.0;

/// Renders the true z-depth (also beyond any max range; +inf where nothing is hit) and
/// labels. Pixels outside the RGB frustum (rgb_hfov × rgb_vfov, centred, same optical
/// centre) get kNotSeenByRgb; kLabelEveryPixel for both labels the whole frame.
RenderedFrame render(const Scene& scene, const PinholeIntrinsics& k, const Eigen::Isometry3d& T_W_C,
                     double rgb_hfov_deg = 68.0, double rgb_vfov_deg = 42.0);

}  // namespace snbv::testing
