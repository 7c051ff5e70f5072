#include "integration_common.hpp"

#include <cmath>

namespace snbv::mapping {

namespace detail {

FrameCheck checkFrame(const DepthImage& depth, const LabelImage* labels,
                      const MappingConfig& config) noexcept {
  const PinholeIntrinsics& k = depth.intrinsics;
  if (k.width_px <= 0 || k.height_px <= 0 || k.width_px > config.max_image_width_px ||
      k.height_px > config.max_image_height_px)
    return {Reject::kSize,
            {StatusCode::kInvalidArgument, "depth frame: size is zero or above max_image_*_px"}};
  if (!(std::isfinite(k.fx_px) && k.fx_px > 0.0) || !(std::isfinite(k.fy_px) && k.fy_px > 0.0) ||
      !std::isfinite(k.cx_px) || !std::isfinite(k.cy_px))
    return {Reject::kIntrinsics,
            {StatusCode::kInvalidArgument, "depth frame: intrinsics not finite and positive"}};
  {
    // Each image edge within 85° of the optical axis, principal point within one image
    // size of the image: bounds the frustum the fast integrator walks.
    const double kMaxTan = 11.43;  // tan(85°)
    const double edges[4] = {(-0.5 - k.cx_px) / k.fx_px, (k.width_px - 0.5 - k.cx_px) / k.fx_px,
                             (-0.5 - k.cy_px) / k.fy_px, (k.height_px - 0.5 - k.cy_px) / k.fy_px};
    for (double e : edges) {
      if (!(std::abs(e) <= kMaxTan))
        return {Reject::kIntrinsics,
                {StatusCode::kInvalidArgument,
                 "depth frame: intrinsics give a field of view beyond 170 degrees"}};
    }
  }
  if (depth.depth_m == nullptr)
    return {Reject::kBuffer, {StatusCode::kInvalidArgument, "depth frame: null depth buffer"}};
  if (labels != nullptr && (labels->width_px != k.width_px || labels->height_px != k.height_px ||
                            labels->instance == nullptr || labels->class_id == nullptr))
    return {Reject::kBuffer,
            {StatusCode::kInvalidArgument, "label image: size differs from the depth frame or null buffer"}};
  const Eigen::Matrix3d R = depth.T_W_C.linear();
  const Eigen::Vector3d t = depth.T_W_C.translation();
  if (!R.allFinite() || !t.allFinite())
    return {Reject::kPose, {StatusCode::kInvalidArgument, "depth frame: T_W_C has NaN or Inf"}};
  const double orth_err = (R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
  if (orth_err > 1e-4 || R.determinant() < 0.0)
    return {Reject::kPose,
            {StatusCode::kInvalidArgument, "depth frame: T_W_C rotation is not a unit rotation"}};
  // Positions beyond ±100 km would lose float precision in voxel coordinates.
  if (t.cwiseAbs().maxCoeff() > 1e5)
    return {Reject::kPose, {StatusCode::kInvalidArgument, "depth frame: T_W_C translation beyond 100 km"}};
  return {};
}

void countRejection(IntegrationCounters& c, Reject r) noexcept {
  ++c.frames_rejected;
  switch (r) {
    case Reject::kSize: ++c.rejected_size; break;
    case Reject::kIntrinsics: ++c.rejected_intrinsics; break;
    case Reject::kBuffer: ++c.rejected_buffer; break;
    case Reject::kPose: ++c.rejected_pose; break;
    case Reject::kNone: break;
  }
}

void accumulate(FrameReport& t, const FrameReport& f) noexcept {
  t.pixels_used += f.pixels_used;
  t.pixels_nan_inf += f.pixels_nan_inf;
  t.pixels_nonpositive += f.pixels_nonpositive;
  t.pixels_too_close += f.pixels_too_close;
  t.pixels_over_range += f.pixels_over_range;
  t.voxel_updates += f.voxel_updates;
  t.label_updates += f.label_updates;
  t.label_bad_class += f.label_bad_class;
  t.blocks_visited += f.blocks_visited;
  t.blocks_touched += f.blocks_touched;
  t.blocks_refused += f.blocks_refused;
}

}  // namespace detail

Status validateFrame(const DepthImage& depth, const LabelImage* labels,
                     const MappingConfig& config) noexcept {
  return detail::checkFrame(depth, labels, config).status;
}

}  // namespace snbv::mapping
