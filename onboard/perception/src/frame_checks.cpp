#include "snbv/perception/frame_checks.hpp"

#include <cmath>

namespace snbv {

Status checkIntrinsics(const PinholeIntrinsics& k, int width_px, int height_px) noexcept {
  if (width_px > 0 && k.width_px != width_px)
    return {StatusCode::kInvalidArgument, "image width differs from the configured width"};
  if (height_px > 0 && k.height_px != height_px)
    return {StatusCode::kInvalidArgument, "image height differs from the configured height"};
  if (k.width_px < 1 || k.width_px > 4096 || k.height_px < 1 || k.height_px > 4096) {
    return {StatusCode::kInvalidArgument, "image size outside [1, 4096] px"};
  }
  if (!(std::isfinite(k.fx_px) && std::isfinite(k.fy_px) && k.fx_px > 0.0 && k.fy_px > 0.0)) {
    return {StatusCode::kInvalidArgument, "focal length not finite and positive"};
  }
  if (!(std::isfinite(k.cx_px) && std::isfinite(k.cy_px))) {
    return {StatusCode::kInvalidArgument, "principal point not finite"};
  }
  return Status::ok();
}

Status checkPose(const Eigen::Isometry3d& T) noexcept {
  const Eigen::Matrix3d R = T.linear();
  if (!R.allFinite() || !T.translation().allFinite()) {
    return {StatusCode::kInvalidArgument, "pose has a NaN or infinite entry"};
  }
  const double orthonormality = (R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
  if (!(orthonormality <= kRotationTolerance) || !(std::abs(R.determinant() - 1.0) <= kRotationTolerance)) {
    return {StatusCode::kInvalidArgument, "pose rotation is not orthonormal with determinant +1"};
  }
  return Status::ok();
}

}  // namespace snbv
