#pragma once
// A depth + RGB rig over a synthetic scene, producing DepthImage / InstanceMasks views of
// buffers it owns, for the perception tests and benchmark.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <utility>
#include <vector>

#include "snbv/msgs/frames.hpp"
#include "snbv/perception/config.hpp"
#include "synthetic_scene.hpp"

namespace snbv::testing {

inline constexpr int kNoObject = -1;

/// Renders z-depth (m, 0 for no hit) and the scene object (the primitive's instance id,
/// kNoObject for no hit) per pixel of a camera at T_W_C.
inline void renderObjects(const Scene& scene, const PinholeIntrinsics& k, const Eigen::Isometry3d& T_W_C,
                          std::vector<float>* depth_m, std::vector<int>* object) {
  const RenderedFrame r = render(scene, k, T_W_C, kLabelEveryPixel, kLabelEveryPixel);
  const std::size_t n = r.depth_m.size();
  if (depth_m != nullptr) depth_m->assign(n, 0.0f);
  if (object != nullptr) object->assign(n, kNoObject);
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(r.depth_m[i])) continue;
    if (depth_m != nullptr) (*depth_m)[i] = r.depth_m[i];
    if (object != nullptr) (*object)[i] = r.instance[i];
  }
}

struct Detection {
  int object;  // scene object the mask covers
  ClassId class_id;
  float score = 0.9f;
};

/// Paper Table 1 cameras: depth 87°×58°, RGB 68°×42°, both looking along the same axis.
struct Rig {
  explicit Rig(int depth_w = 212, int depth_h = 120, int rgb_w = 160, int rgb_h = 96) {
    config.camera.depth_width_px = depth_w;
    config.camera.depth_height_px = depth_h;
    depth_k = intrinsicsFromFov(depth_w, depth_h, config.camera.depth_hfov_deg, config.camera.depth_vfov_deg);
    rgb_k = intrinsicsFromFov(rgb_w, rgb_h, config.camera.rgb_hfov_deg, config.camera.rgb_vfov_deg);
  }
  PerceptionConfig config;
  PinholeIntrinsics depth_k;
  PinholeIntrinsics rgb_k;
  Eigen::Isometry3d T_C_RGB = Eigen::Isometry3d::Identity();
};

struct Frame {
  std::vector<float> depth;
  std::vector<int> depth_object;  // scene object per depth pixel
  std::vector<int> rgb_object;    // scene object per RGB pixel
  std::vector<std::uint8_t> mask_index;
  DepthImage image;
  InstanceMasks masks;

  /// Points the views at this object's buffers (call after any copy or move).
  void bind() {
    image.depth_m = depth.data();
    masks.mask_index = mask_index.data();
  }
  [[nodiscard]] int objectAt(std::size_t i) const { return depth_object[i]; }
};

/// Grows (radius_px > 0) or shrinks (< 0) mask `m`'s pixels by a square of the radius.
inline void reshapeMask(std::vector<std::uint8_t>& index, int w, int h, std::uint8_t m, int radius_px) {
  const std::vector<std::uint8_t> src = index;
  const int r = std::abs(radius_px);
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      bool any = false;
      bool all = true;
      for (int dv = -r; dv <= r; ++dv) {
        for (int du = -r; du <= r; ++du) {
          const int uu = std::clamp(u + du, 0, w - 1);
          const int vv = std::clamp(v + dv, 0, h - 1);
          const bool in = src[static_cast<std::size_t>(vv * w + uu)] == m;
          any = any || in;
          all = all && in;
        }
      }
      auto& dst = index[static_cast<std::size_t>(v * w + u)];
      if (radius_px > 0 && any) dst = m;
      if (radius_px < 0 && dst == m && !all) dst = kNoMask;
    }
  }
}

inline Frame renderFrame(const Scene& scene, const Rig& rig, const Eigen::Isometry3d& T_W_C,
                         const std::vector<Detection>& detections) {
  Frame f;
  renderObjects(scene, rig.depth_k, T_W_C, &f.depth, &f.depth_object);
  renderObjects(scene, rig.rgb_k, T_W_C * rig.T_C_RGB, nullptr, &f.rgb_object);
  f.mask_index.assign(f.rgb_object.size(), kNoMask);
  for (std::size_t i = 0; i < f.rgb_object.size(); ++i) {
    for (std::size_t m = 0; m < detections.size(); ++m) {
      if (detections[m].object == f.rgb_object[i]) f.mask_index[i] = static_cast<std::uint8_t>(m);
    }
  }
  f.image.intrinsics = rig.depth_k;
  f.image.T_W_C = T_W_C;
  f.masks.intrinsics = rig.rgb_k;
  f.masks.T_C_RGB = rig.T_C_RGB;
  f.masks.mask_count = static_cast<int>(detections.size());
  for (std::size_t m = 0; m < detections.size(); ++m) {
    f.masks.detections[m] = InstanceDetection{detections[m].class_id, detections[m].score};
  }
  f.bind();
  return f;
}

/// Object ids of the scenes below.
enum Objects : int { kWall = 1, kFloor = 2, kBoxA = 10, kBoxB = 11, kBoxC = 12 };

/// A wall 3 m ahead (x = 3), a floor (z = 0), and boxes standing on the floor.
inline Scene roomScene(bool floor = true) {
  Scene s;
  s.has_room = false;
  s.planes.push_back({Eigen::Vector3d::UnitX(), 3.0, kWall});
  if (floor) s.planes.push_back({Eigen::Vector3d::UnitZ(), 0.0, kFloor});
  return s;
}

/// The camera 1.2 m above the floor looking at the wall, slightly down.
inline Eigen::Isometry3d defaultPose() {
  return lookAt(Eigen::Vector3d(0.0, 0.0, 1.2), Eigen::Vector3d(3.0, 0.0, 0.6));
}

}  // namespace snbv::testing
