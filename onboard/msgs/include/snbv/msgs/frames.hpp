#pragma once
/// Camera frames as they enter perception and mapping. All images are row-major views
/// of memory the caller owns; nothing here allocates. Frames: C is the depth camera's
/// optical frame (x right, y down, z forward, metres); T_W_C maps points of C into W.

#include <Eigen/Geometry>
#include <cstdint>

#include "snbv/common/clock.hpp"
#include "snbv/msgs/coco.hpp"

namespace snbv {

/// Pinhole intrinsics of an undistorted image: pixel (u, v) of a point (x, y, z) in the
/// camera frame is (fx·x/z + cx, fy·y/z + cy); pixel centres at integer + 0.5 are not
/// assumed: (u, v) = (0, 0) is the centre of the first pixel.
struct PinholeIntrinsics {
  int width_px = 0;
  int height_px = 0;
  double fx_px = 0.0;
  double fy_px = 0.0;
  double cx_px = 0.0;
  double cy_px = 0.0;
};

/// One depth image: z-depth along the optical axis, metres; 0, NaN or Inf mean "no reading".
struct DepthImage {
  TimePoint stamp{};
  PinholeIntrinsics intrinsics;
  const float* depth_m = nullptr;                           ///< width × height values, row-major
  Eigen::Isometry3d T_W_C = Eigen::Isometry3d::Identity();  ///< camera pose at `stamp`
};

/// Instance label per depth pixel, produced by perception from the RGB frame's instance
/// masks and the depth segments (already registered to the depth image).
inline constexpr std::uint16_t kNoInstance = 0;  ///< seen by RGB, no instance (background)
inline constexpr std::uint16_t kNotSeenByRgb =
    0xFFFF;  ///< no label evidence: outside the RGB frustum, or no depth segment (invalid depth)

struct LabelImage {
  int width_px = 0;  ///< same as the depth image
  int height_px = 0;
  const std::uint16_t* instance = nullptr;  ///< global instance id per pixel, or the two values above
  const ClassId* class_id = nullptr;        ///< semantic class per pixel (kBackgroundClass where none)
};

/// Instance masks of one RGB frame, as a detector (Mask R-CNN) or the SIL camera gives
/// them: per pixel, the index of the mask covering it (overlaps resolved by score before
/// this point), and per mask its COCO class and score.
inline constexpr std::uint8_t kNoMask = 0xFF;

struct InstanceDetection {
  ClassId class_id = kBackgroundClass;
  float score = 0.0f;  ///< in [0, 1]
};

struct InstanceMasks {
  static constexpr int kMaxMasks = 64;
  TimePoint stamp{};
  PinholeIntrinsics intrinsics;              ///< of the RGB image
  const std::uint8_t* mask_index = nullptr;  ///< width × height mask indices, kNoMask for none
  int mask_count = 0;                        ///< ≤ kMaxMasks
  InstanceDetection detections[kMaxMasks];
  Eigen::Isometry3d T_C_RGB = Eigen::Isometry3d::Identity();  ///< RGB camera in the depth camera frame
};

}  // namespace snbv
