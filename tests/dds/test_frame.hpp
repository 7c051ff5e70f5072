#pragma once
// A synthetic camera frame with owned buffers: depth ramp, two instance masks.

#include <cmath>
#include <cstdint>
#include <vector>

#include "snbv/msgs/frames.hpp"

namespace snbv::dds::testing {

struct TestFrame {
  std::vector<float> depth_m;
  std::vector<std::uint8_t> mask_index;
  DepthImage depth;
  InstanceMasks masks;
};

inline TestFrame makeFrame(int w, int h, int rgb_w, int rgb_h, TimePoint stamp, double x_m) {
  TestFrame f;
  f.depth_m.resize(static_cast<std::size_t>(w * h));
  for (int v = 0; v < h; ++v)
    for (int u = 0; u < w; ++u)
      f.depth_m[static_cast<std::size_t>(v * w + u)] = 0.5f + 0.001f * static_cast<float>(u + v);
  f.depth_m[0] = std::nanf("");  // "no reading" survives the trip
  f.mask_index.assign(static_cast<std::size_t>(rgb_w * rgb_h), kNoMask);
  for (int v = 0; v < rgb_h / 2; ++v)
    for (int u = 0; u < rgb_w / 2; ++u) f.mask_index[static_cast<std::size_t>(v * rgb_w + u)] = 0;
  for (int v = rgb_h / 2; v < rgb_h; ++v)
    for (int u = rgb_w / 2; u < rgb_w; ++u) f.mask_index[static_cast<std::size_t>(v * rgb_w + u)] = 1;
  f.depth.stamp = stamp;
  f.depth.intrinsics = {w, h, 0.8 * w, 0.8 * w, 0.5 * w, 0.5 * h};
  f.depth.depth_m = f.depth_m.data();
  f.depth.T_W_C = Eigen::Isometry3d::Identity();
  f.depth.T_W_C.translation() = Eigen::Vector3d(x_m, 2.0, 1.5);
  f.depth.T_W_C.linear() = Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  f.masks.stamp = stamp;
  f.masks.intrinsics = {rgb_w, rgb_h, 0.7 * rgb_w, 0.7 * rgb_w, 0.5 * rgb_w, 0.5 * rgb_h};
  f.masks.mask_index = f.mask_index.data();
  f.masks.mask_count = 2;
  f.masks.detections[0] = {1, 0.9f};   // person
  f.masks.detections[1] = {57, 0.6f};  // chair
  return f;
}

}  // namespace snbv::dds::testing
