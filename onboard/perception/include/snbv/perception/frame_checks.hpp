#pragma once
/// Validation of frames that arrive from outside (camera driver, SIL camera): the checks
/// perception runs before it touches any state. Plain functions; no allocation, O(1).

#include <Eigen/Geometry>

#include "snbv/common/status.hpp"
#include "snbv/msgs/frames.hpp"

namespace snbv {

/// Largest deviation of RᵀR from I (and of det R from 1) accepted as a rotation.
inline constexpr double kRotationTolerance = 1e-4;

/// kInvalidArgument unless `k` is `width_px` × `height_px` (when those are > 0; pass 0 to
/// accept any size in [1, 4096]) with finite, positive focal lengths and a finite centre.
[[nodiscard]] Status checkIntrinsics(const PinholeIntrinsics& k, int width_px, int height_px) noexcept;

/// kInvalidArgument unless the transform's rotation is finite and orthonormal with det +1
/// (within kRotationTolerance) and its translation is finite (m).
[[nodiscard]] Status checkPose(const Eigen::Isometry3d& T) noexcept;

}  // namespace snbv
