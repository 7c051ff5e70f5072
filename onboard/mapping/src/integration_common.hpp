#pragma once
// Inside of the mapping module: the per-voxel update rules both integrators share, so
// that the fast and the reference integrator differ only in which voxels they visit.

#include <cmath>
#include <cstdint>
#include <limits>

#include "snbv/mapping/integrator.hpp"

namespace snbv::mapping::detail {

struct UpdateParams {
  float tau = 0.3f;              ///< τ, m
  float dropoff_eps = 0.1f;      ///< ε: drop-off starts one voxel behind the surface
  float inv_dropoff_den = 1.0f;  ///< 1 / (τ − ε)
  bool dropoff = true;
  float max_weight = 1e4f;
  float min_range_m = 0.1f;
  float max_range_m = 5.0f;
  /// Readings in (max_range_m, clear_limit_m] clear free space up to max_range_m
  /// (clear_limit_m = max_range_m when clearing is off, FLT_MAX when on: any finite one).
  float clear_limit_m = 5.0f;
};

inline UpdateParams makeParams(const SemanticTsdfMap& map) noexcept {
  const MappingConfig& c = map.config();
  UpdateParams p;
  p.tau = map.truncation();
  p.dropoff_eps = map.voxelSize();
  // τ ≥ 1 voxel by config; with τ = ε the drop-off degenerates to "none".
  p.dropoff = c.use_weight_dropoff && p.tau > p.dropoff_eps;
  p.inv_dropoff_den = p.dropoff ? 1.0f / (p.tau - p.dropoff_eps) : 0.0f;
  p.max_weight = static_cast<float>(c.max_weight);
  p.min_range_m = static_cast<float>(c.min_range_m);
  p.max_range_m = static_cast<float>(c.max_range_m);
  p.clear_limit_m = c.clear_beyond_range ? std::numeric_limits<float>::max() : p.max_range_m;
  return p;
}

/// A depth reading the integrators use: finite, inside [min_range, max_range].
inline bool depthUsable(float d, const UpdateParams& p) noexcept {
  return d >= p.min_range_m && d <= p.max_range_m;
}

/// A reading beyond max_range_m that clears free space in front of it (finite, and
/// clearing on).
inline bool depthClears(float d, const UpdateParams& p) noexcept {
  return d > p.max_range_m && d <= p.clear_limit_m;
}

/// Classifies one pixel into the report's counters.
inline void countPixel(float d, const UpdateParams& p, FrameReport& r) noexcept {
  if (depthUsable(d, p))
    ++r.pixels_used;
  else if (!std::isfinite(d))
    ++r.pixels_nan_inf;
  else if (d <= 0.0f)
    ++r.pixels_nonpositive;
  else if (d < p.min_range_m)
    ++r.pixels_too_close;
  else
    ++r.pixels_over_range;
}

/// voxblox TSDF update of one voxel from one reading: sdf (m, along the ray), w_point =
/// 1/z² of the reading. Returns false when the voxel is not updated (sdf < −τ, or the
/// dropped-off weight vanishes).
inline bool updateTsdf(TsdfVoxel& v, float sdf, float w_point, const UpdateParams& p) noexcept {
  if (sdf < -p.tau) return false;
  float w = w_point;
  if (p.dropoff && sdf < -p.dropoff_eps) w *= (p.tau + sdf) * p.inv_dropoff_den;
  const float new_w = v.weight + w;
  if (!(new_w > 1e-12f)) return false;
  const float d = sdf < p.tau ? sdf : p.tau;
  v.distance_m = (v.distance_m * v.weight + d * w) / new_w;
  v.weight = new_w < p.max_weight ? new_w : p.max_weight;
  return true;
}

/// voxblox++-style label vote. `cls` must be a valid class id (< kClassCount).
inline void updateLabel(LabelVoxel& l, BlockHeader& h, std::uint16_t instance, ClassId cls) noexcept {
  if (l.observations == 0xFFFFu) {  // saturating: halve both, the ratio stays
    l.observations = static_cast<std::uint16_t>(l.observations >> 1);
    l.label_count = static_cast<std::uint16_t>(l.label_count >> 1);
  }
  ++l.observations;
  if (l.label_count == 0) {
    l.instance = instance;
    l.class_id = cls;
    l.label_count = 1;
  } else if (l.instance == instance) {
    ++l.label_count;
    l.class_id = cls;  // perception's instance table may have re-voted the class
  } else {
    --l.label_count;
    return;
  }
  h.classes[cls >> 6] |= std::uint64_t{1} << (cls & 63);
}

/// Label of a pixel after the class check; false when the RGB camera did not see it.
inline bool pixelLabel(const LabelImage* labels, std::size_t pixel, std::uint16_t& instance, ClassId& cls,
                       FrameReport& r) noexcept {
  if (labels == nullptr) return false;
  instance = labels->instance[pixel];
  if (instance == kNotSeenByRgb) return false;
  cls = labels->class_id[pixel];
  if (cls >= kClassCount) {
    ++r.label_bad_class;
    cls = kBackgroundClass;
  }
  return true;
}

/// Pose as floats: R_CW row-major and t_CW; and the camera centre in W.
struct CameraPose {
  float R_CW[9];
  float t_CW[3];
  Eigen::Vector3f origin_W;
  Eigen::Matrix3f R_WC;
};

inline CameraPose makePose(const Eigen::Isometry3d& T_W_C) noexcept {
  CameraPose cp;
  const Eigen::Matrix3d R_CW = T_W_C.linear().transpose();
  const Eigen::Vector3d t_CW = -R_CW * T_W_C.translation();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) cp.R_CW[r * 3 + c] = static_cast<float>(R_CW(r, c));
    cp.t_CW[r] = static_cast<float>(t_CW(r));
  }
  cp.origin_W = T_W_C.translation().cast<float>();
  cp.R_WC = T_W_C.linear().cast<float>();
  return cp;
}

enum class Reject : std::uint8_t { kNone, kSize, kIntrinsics, kBuffer, kPose };
struct FrameCheck {
  Reject reject = Reject::kNone;
  Status status;
};
[[nodiscard]] FrameCheck checkFrame(const DepthImage& depth, const LabelImage* labels,
                                    const MappingConfig& config) noexcept;
void countRejection(IntegrationCounters& c, Reject r) noexcept;
void accumulate(FrameReport& total, const FrameReport& frame) noexcept;

}  // namespace snbv::mapping::detail
