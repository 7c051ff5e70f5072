#pragma once
/// The one place where the onboard frames (world W = ENU, body B = FLU) meet MAVLink's
/// (local NED, body FRD). Everything that crosses the link goes through these functions;
/// nothing else in the code base flips axes. Pure, allocation-free, any thread.
///
///   p_NED = (p_ENU.y, p_ENU.x, -p_ENU.z)           (the same map both ways)
///   yaw_NED = pi/2 - yaw_ENU   (wrapped to (-pi, pi]) yaw rate flips sign
///   q_NED_FRD = q_NED_ENU * q_ENU_FLU * q_FLU_FRD
///   omega_FRD = (omega_FLU.x, -omega_FLU.y, -omega_FLU.z)

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "snbv/firmware_bridge/mavlink.hpp"
#include "snbv/msgs/vehicle.hpp"

namespace snbv::ned {

[[nodiscard]] Eigen::Vector3d fromEnu(const Eigen::Vector3d& v_enu) noexcept;
[[nodiscard]] Eigen::Vector3d toEnu(const Eigen::Vector3d& v_ned) noexcept;
/// Wraps an angle to (-pi, pi].
[[nodiscard]] double wrapAngle(double a_rad) noexcept;
[[nodiscard]] double yawFromEnu(double yaw_enu_rad) noexcept;
[[nodiscard]] double yawToEnu(double yaw_ned_rad) noexcept;
[[nodiscard]] double yawRateFromEnu(double rate_enu_radps) noexcept;
[[nodiscard]] double yawRateToEnu(double rate_ned_radps) noexcept;
/// q_W_B (FLU body into ENU world) -> q_NED_FRD, and back.
[[nodiscard]] Eigen::Quaterniond attitudeFromEnu(const Eigen::Quaterniond& q_enu_flu) noexcept;
[[nodiscard]] Eigen::Quaterniond attitudeToEnu(const Eigen::Quaterniond& q_ned_frd) noexcept;
[[nodiscard]] Eigen::Vector3d bodyRatesFromFlu(const Eigen::Vector3d& omega_flu) noexcept;
[[nodiscard]] Eigen::Vector3d bodyRatesToFlu(const Eigen::Vector3d& omega_frd) noexcept;

/// A setpoint in W as a SET_POSITION_TARGET_LOCAL_NED (position, velocity, yaw, yaw rate
/// used; acceleration ignored). `time_boot_ms` is left for the caller.
[[nodiscard]] mavlink::SetPositionTargetLocalNed toMavlink(const Setpoint& sp, std::uint8_t target_system,
                                                           std::uint8_t target_component) noexcept;
/// The setpoint in W carried by a position target; fields the mask ignores are zero.
[[nodiscard]] Setpoint fromMavlink(const mavlink::PositionTarget& m) noexcept;
/// Vehicle state in W from LOCAL_POSITION_NED and ATTITUDE_QUATERNION.
[[nodiscard]] VehicleState fromMavlink(const mavlink::LocalPositionNed& pos,
                                       const mavlink::AttitudeQuaternion& att) noexcept;
/// And the autopilot's side of it.
[[nodiscard]] mavlink::LocalPositionNed localPositionFromState(const VehicleState& s) noexcept;
[[nodiscard]] mavlink::AttitudeQuaternion attitudeFromState(const VehicleState& s) noexcept;

}  // namespace snbv::ned
