#pragma once
/// Where the camera sits on the vehicle.

#include <Eigen/Geometry>

namespace snbv::sim {

/// Pose T_B_C of the depth camera's optical frame C (x right, y down, z forward) in the body
/// frame B (FLU): looking along B's x axis, mounted at p_B_C [m], tilted down by
/// pitch_down_deg about B's y axis. Pure.
[[nodiscard]] Eigen::Isometry3d cameraMount(const Eigen::Vector3d& p_B_C, double pitch_down_deg) noexcept;

}  // namespace snbv::sim
