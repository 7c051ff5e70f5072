#include "decode.hpp"

#include <cmath>
#include <cstring>

namespace snbv::dds::detail {

namespace {

constexpr std::size_t kMaxDetections = static_cast<std::size_t>(InstanceMasks::kMaxMasks);
constexpr const char* kEncoding32F = "32FC1";
constexpr const char* kEncoding16U = "16UC1";

bool finite(double x) noexcept {
  return std::isfinite(x);
}

/// kBadSize for a zero size, kTooLarge beyond the limits.
Verdict sizeWithinLimits(std::uint32_t width, std::uint32_t height, const DecodeLimits& limits,
                         const char* zero_reason, const char* large_reason) noexcept {
  if (width == 0 || height == 0) return {Reject::kBadSize, zero_reason};
  if (width > limits.max_width_px || height > limits.max_height_px) return {Reject::kTooLarge, large_reason};
  return {};
}

/// The encoding string compared within its buffer: Cyclone NUL-terminates strings, but a
/// null pointer is possible in a hand-made sample.
bool encodingIs(const char* encoding, const char* want) noexcept {
  return encoding != nullptr && std::strcmp(encoding, want) == 0;
}

}  // namespace

bool poseValid(const geometry_msgs_msg_dds__Pose_& p) noexcept {
  const auto& t = p.position;
  const auto& q = p.orientation;
  if (!finite(t.x) || !finite(t.y) || !finite(t.z) || !finite(q.x) || !finite(q.y) || !finite(q.z) ||
      !finite(q.w)) {
    return false;
  }
  const double n2 = q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w;
  return n2 > 0.98 && n2 < 1.02;
}

Verdict checkCameraInfo(const sensor_msgs_msg_dds__CameraInfo_& ci, const DecodeLimits& limits,
                        PinholeIntrinsics& out) noexcept {
  const Verdict size = sizeWithinLimits(ci.width, ci.height, limits, "camera info: zero width or height",
                                        "camera info: larger than max_width_px x max_height_px");
  if (!size.ok()) return size;
  const double fx = ci.k[0], cx = ci.k[2], fy = ci.k[4], cy = ci.k[5];
  if (!finite(fx) || !finite(fy) || !finite(cx) || !finite(cy) || fx <= 0.0 || fy <= 0.0) {
    return {Reject::kBadIntrinsics, "camera info: NaN, infinite or non-positive intrinsics"};
  }
  out = {static_cast<int>(ci.width), static_cast<int>(ci.height), fx, fy, cx, cy};
  return {};
}

bool isFloatDepth(const sensor_msgs_msg_dds__Image_& im) noexcept {
  return encodingIs(im.encoding, kEncoding32F);
}

Verdict checkDepth(const sensor_msgs_msg_dds__Image_& im, const DecodeLimits& limits,
                   const PinholeIntrinsics* info) noexcept {
  const bool f32 = isFloatDepth(im);
  const bool u16 = encodingIs(im.encoding, kEncoding16U);
  if ((!f32 && !u16) || im.is_bigendian != 0) {
    return {Reject::kWrongEncoding, "depth: encoding is neither 32FC1 nor 16UC1 little-endian"};
  }
  const Verdict size = sizeWithinLimits(im.width, im.height, limits, "depth: zero width or height",
                                        "depth: larger than max_width_px x max_height_px");
  if (!size.ok()) return size;
  const std::uint64_t row = static_cast<std::uint64_t>(im.width) * (f32 ? 4u : 2u);
  if (im.step < row || im.data._buffer == nullptr ||
      static_cast<std::uint64_t>(im.data._length) != static_cast<std::uint64_t>(im.step) * im.height) {
    return {Reject::kBadSize, "depth: step, width, height and data length disagree"};
  }
  if (info == nullptr) return {Reject::kNoCameraInfo, "depth: no valid camera info yet"};
  if (static_cast<int>(im.width) != info->width_px || static_cast<int>(im.height) != info->height_px) {
    return {Reject::kBadIntrinsics, "depth: camera info is for another image size"};
  }
  if (!f32) return {};  // 16UC1: every value is a distance in mm (0: no reading)
  bool negative = false, non_finite = false;
  for (std::uint32_t v = 0; v < im.height; ++v) {
    const std::uint8_t* px = im.data._buffer + static_cast<std::size_t>(v) * im.step;
    for (std::uint32_t u = 0; u < im.width; ++u) {
      float z = 0.0f;
      std::memcpy(&z, px + 4u * u, sizeof z);
      negative = negative || z < 0.0f;
      non_finite = non_finite || !std::isfinite(z);
    }
  }
  if (negative) return {Reject::kBadDepth, "depth: negative values"};
  if (non_finite && !limits.nan_depth_is_no_reading)
    return {Reject::kBadDepth, "depth: NaN or infinite values"};
  return {};
}

Verdict checkMasks(const snbv_msgs_msg_dds__InstanceMasks_& m, const DecodeLimits& limits) noexcept {
  const Verdict size = sizeWithinLimits(m.width, m.height, limits, "masks: zero width or height",
                                        "masks: larger than max_width_px x max_height_px");
  if (!size.ok()) return size;
  if (m.mask_index._buffer == nullptr ||
      static_cast<std::uint64_t>(m.mask_index._length) != static_cast<std::uint64_t>(m.width) * m.height) {
    return {Reject::kBadSize, "masks: mask_index length is not width x height"};
  }
  if (!finite(m.fx) || !finite(m.fy) || !finite(m.cx) || !finite(m.cy) || m.fx <= 0.0 || m.fy <= 0.0) {
    return {Reject::kBadIntrinsics, "masks: NaN, infinite or non-positive intrinsics"};
  }
  const std::uint32_t count = m.detections._length;
  if (count > kMaxDetections) return {Reject::kBadMasks, "masks: more than 64 detections"};
  if (count > 0 && m.detections._buffer == nullptr)
    return {Reject::kBadSize, "masks: detections without data"};
  for (std::uint32_t i = 0; i < count; ++i) {
    const auto& d = m.detections._buffer[i];
    if (d.class_id >= kClassCount || !std::isfinite(d.score) || d.score < 0.0f || d.score > 1.0f) {
      return {Reject::kBadMasks, "masks: class id outside COCO or score outside [0, 1]"};
    }
  }
  // One pass over the mask image: every labelled pixel must name a listed detection.
  const std::uint8_t* px = m.mask_index._buffer;
  const std::size_t n = m.mask_index._length;
  bool labelled = false;
  std::uint8_t worst = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (px[i] == kNoMask) continue;
    labelled = true;
    worst = px[i] > worst ? px[i] : worst;
  }
  if (labelled && worst >= count)
    return {Reject::kBadMasks, "masks: a pixel names a mask that is not in detections"};
  if (!poseValid(m.rgb_in_depth))
    return {Reject::kBadPose, "masks: rgb_in_depth NaN or not a unit quaternion"};
  return {};
}

void convertDepth(const sensor_msgs_msg_dds__Image_& im, float* out_m) noexcept {
  const auto w = static_cast<std::size_t>(im.width);
  const auto h = static_cast<std::size_t>(im.height);
  const bool f32 = isFloatDepth(im);
  for (std::size_t v = 0; v < h; ++v) {
    const std::uint8_t* row = im.data._buffer + v * im.step;
    float* out = out_m + v * w;
    if (f32) {
      std::memcpy(out, row, w * sizeof(float));
    } else {
      for (std::size_t u = 0; u < w; ++u) {
        std::uint16_t mm = 0;
        std::memcpy(&mm, row + 2 * u, sizeof mm);
        out[u] = static_cast<float>(mm) * 0.001f;  // realsense2_camera: ROS_DEPTH_SCALE 0.001 m per unit
      }
    }
  }
}

}  // namespace snbv::dds::detail
