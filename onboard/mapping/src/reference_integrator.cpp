// The plain integrator: one ray per valid pixel, every voxel it crosses updated.
#include "integration_common.hpp"

namespace snbv::mapping {

Status ReferenceIntegrator::integrate(const DepthImage& depth, const LabelImage* labels) noexcept {
  const detail::FrameCheck check = detail::checkFrame(depth, labels, map_.config());
  if (check.reject != detail::Reject::kNone) {
    detail::countRejection(counters_, check.reject);
    return check.status;
  }
  last_ = {};
  map_.beginFrame();
  const detail::UpdateParams p = detail::makeParams(map_);
  const detail::CameraPose pose = detail::makePose(depth.T_W_C);
  const PinholeIntrinsics& k = depth.intrinsics;
  const float fx = static_cast<float>(k.fx_px), fy = static_cast<float>(k.fy_px);
  const float cx = static_cast<float>(k.cx_px), cy = static_cast<float>(k.cy_px);
  const std::uint32_t frame = map_.frameCounter();
  const bool own_pixel = mode_ == Mode::kOwnPixel;

  for (int v = 0; v < k.height_px; ++v) {
    for (int u = 0; u < k.width_px; ++u) {
      const std::size_t pixel =
          static_cast<std::size_t>(v) * static_cast<std::size_t>(k.width_px) + static_cast<std::size_t>(u);
      const float z_read = depth.depth_m[pixel];
      detail::countPixel(z_read, p, last_);
      // A reading beyond max_range_m clears free space up to max_range_m (no surface).
      const bool clears = !detail::depthUsable(z_read, p) && detail::depthClears(z_read, p);
      if (!detail::depthUsable(z_read, p) && !clears) continue;
      const float z = clears ? p.max_range_m : z_read;
      const Eigen::Vector3f point_C((static_cast<float>(u) - cx) / fx * z,
                                    (static_cast<float>(v) - cy) / fy * z, z);
      const Eigen::Vector3f point_W = pose.R_WC * point_C + pose.origin_W;
      const Eigen::Vector3f ray_W = point_W - pose.origin_W;
      const float range = ray_W.norm();
      const Eigen::Vector3f dir_W = ray_W / range;
      const float w_point = 1.0f / (z * z);
      std::uint16_t instance = 0;
      ClassId cls = kBackgroundClass;
      const bool labelled = detail::pixelLabel(labels, pixel, instance, cls, last_);

      GridIndex cached{INT32_MIN, INT32_MIN, INT32_MIN};
      std::uint32_t slot = kNoSlot;
      map_.walkRay(pose.origin_W, dir_W, range + p.tau, [&](const GridIndex& vox, float) {
        const Eigen::Vector3f center_W = map_.voxelCenter(vox);
        float sdf = range - (center_W - pose.origin_W).dot(dir_W);
        if (clears) {
          // Free space only, in front of max_range_m (by the voxel centre's depth).
          if ((pose.R_WC.transpose() * (center_W - pose.origin_W)).z() > p.max_range_m) return true;
          sdf = p.tau;
        }
        if (sdf < -p.tau) return true;
        if (own_pixel) {
          // Only the ray of the pixel this voxel's centre projects to may update it.
          const Eigen::Vector3f c_C = pose.R_WC.transpose() * (center_W - pose.origin_W);
          if (!(c_C.z() > 1e-4f)) return true;
          const float uf = fx * c_C.x() / c_C.z() + cx + 0.5f;
          const float vf = fy * c_C.y() / c_C.z() + cy + 0.5f;
          if (!(uf >= 0.0f && vf >= 0.0f) || static_cast<int>(uf) != u || static_cast<int>(vf) != v)
            return true;
        }
        const GridIndex b = map_.blockOfVoxel(vox);
        if (!(b == cached)) {
          cached = b;
          bool created = false;
          slot = map_.allocateBlock(b, pose.origin_W, &created);
          if (slot == kNoSlot) ++last_.blocks_refused;
        }
        if (slot == kNoSlot) return true;
        const int i = map_.linearInBlock(vox);
        if (detail::updateTsdf(map_.tsdfBlock(slot)[i], sdf, w_point, p)) {
          ++last_.voxel_updates;
          BlockHeader& h = map_.header(slot);
          if (h.last_update_frame != frame) {
            h.last_update_frame = frame;
            ++last_.blocks_touched;
          }
          if (labelled && sdf < p.tau && sdf > -p.tau) {
            detail::updateLabel(map_.labelBlock(slot)[i], h, instance, cls);
            ++last_.label_updates;
          }
        }
        return true;
      });
    }
  }
  ++counters_.frames_integrated;
  detail::accumulate(counters_.pixels, last_);
  if (last_.blocks_refused > 0) {
    ++counters_.frames_partial;
    return {StatusCode::kResourceExhausted, "mapping: block pool full, part of the frame not integrated"};
  }
  return Status::ok();
}

}  // namespace snbv::mapping
