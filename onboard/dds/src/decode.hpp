#pragma once
// Inside of the DDS module: the checks a camera sample must pass before it may reach the
// map, and the depth conversion, as pure functions of the deserialised sample (so that
// they can be fuzzed without a network: tests/fuzz/fuzz_dds_samples.cpp). No allocation,
// no Cyclone calls; a sample's sequences are read only within their _length.

#include <cstdint>

#include "snbv/msgs/frames.hpp"
#include "snbv_ros2.h"

namespace snbv::dds::detail {

enum class Reject : std::uint8_t {
  kNone,
  kWrongEncoding,
  kBadSize,
  kTooLarge,
  kBadIntrinsics,
  kNoCameraInfo,
  kBadMasks,
  kBadPose,
  kBadDepth,
};

/// The outcome of a check: kNone, or why (with a static text for lastRejectReason()).
struct Verdict {
  Reject reject = Reject::kNone;
  const char* reason = "";
  [[nodiscard]] bool ok() const noexcept { return reject == Reject::kNone; }
};

struct DecodeLimits {
  std::uint32_t max_width_px = 0;
  std::uint32_t max_height_px = 0;
  bool nan_depth_is_no_reading = false;
};

/// A camera info: its size within limits, finite positive focal lengths. Fills `out`.
[[nodiscard]] Verdict checkCameraInfo(const sensor_msgs_msg_dds__CameraInfo_& ci, const DecodeLimits& limits,
                                      PinholeIntrinsics& out) noexcept;
/// A depth image: 32FC1 or 16UC1 little-endian, size within limits, step/length
/// consistent, the camera info's size (`info` null: none yet), and for 32FC1 no negative
/// (and unless allowed, no NaN/Inf) value. O(pixels) for 32FC1.
[[nodiscard]] Verdict checkDepth(const sensor_msgs_msg_dds__Image_& im, const DecodeLimits& limits,
                                 const PinholeIntrinsics* info) noexcept;
/// Instance masks: size and length, intrinsics, ≤ 64 detections of COCO classes with
/// scores in [0, 1], every labelled pixel naming a listed detection, T_C_RGB finite and unit.
[[nodiscard]] Verdict checkMasks(const snbv_msgs_msg_dds__InstanceMasks_& m,
                                 const DecodeLimits& limits) noexcept;
/// True for 32FC1 (after checkDepth accepted it, the only other encoding is 16UC1).
[[nodiscard]] bool isFloatDepth(const sensor_msgs_msg_dds__Image_& im) noexcept;
/// Depth in metres into `out_m` (width × height), from an image checkDepth accepted.
void convertDepth(const sensor_msgs_msg_dds__Image_& im, float* out_m) noexcept;
/// A geometry_msgs/Pose with finite values and a unit quaternion (±2 %).
[[nodiscard]] bool poseValid(const geometry_msgs_msg_dds__Pose_& p) noexcept;

}  // namespace snbv::dds::detail
