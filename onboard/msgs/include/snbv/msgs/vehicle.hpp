#pragma once
/// Vehicle state and setpoints exchanged between planning, the autopilot link and the
/// SIL. Frames: W is the world frame, ENU (x east, y north, z up), metres; B is the body
/// frame, FLU (x forward, y left, z up). MAVLink's NED is converted in exactly one place
/// (firmware_bridge), never here.

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "snbv/common/clock.hpp"

namespace snbv {

/// Estimated or simulated state of the vehicle.
struct VehicleState {
  TimePoint stamp{};                                          ///< when the state was valid
  Eigen::Vector3d p_W_B = Eigen::Vector3d::Zero();            ///< position of B in W [m]
  Eigen::Vector3d v_W = Eigen::Vector3d::Zero();              ///< velocity in W [m/s]
  Eigen::Quaterniond q_W_B = Eigen::Quaterniond::Identity();  ///< attitude: rotates B vectors into W
  Eigen::Vector3d omega_B = Eigen::Vector3d::Zero();          ///< body rates in B [rad/s]
  bool armed = false;
};

/// One position/velocity/yaw target for the autopilot, in W. Velocity and yaw rate are
/// feed-forward terms of the trajectory at the same instant.
struct Setpoint {
  TimePoint stamp{};                              ///< the trajectory time it samples
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();  ///< position target [m]
  Eigen::Vector3d v_W = Eigen::Vector3d::Zero();  ///< velocity feed-forward [m/s]
  Eigen::Vector3d a_W = Eigen::Vector3d::Zero();  ///< acceleration feed-forward [m/s²]
  double yaw_rad = 0.0;                           ///< heading of B's x axis from W's x axis, CCW
  double yaw_rate_radps = 0.0;                    ///< yaw-rate feed-forward [rad/s]
};

}  // namespace snbv
