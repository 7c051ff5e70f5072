#include "snbv/firmware_bridge/ned.hpp"

#include <cmath>
#include <numbers>

namespace snbv::ned {
namespace {
// R_NED_ENU swaps x and y and negates z: a half turn about (1, 1, 0)/sqrt(2).
const Eigen::Quaterniond& qNedEnu() noexcept {
  static const Eigen::Quaterniond q(0.0, std::numbers::sqrt2 / 2.0, std::numbers::sqrt2 / 2.0, 0.0);
  return q;
}
// R_FLU_FRD negates y and z: a half turn about x.
const Eigen::Quaterniond& qFluFrd() noexcept {
  static const Eigen::Quaterniond q(0.0, 1.0, 0.0, 0.0);
  return q;
}
float f(double v) noexcept {
  return static_cast<float>(v);
}
// A MAVLink local-frame message's position x, y, z and velocity vx, vy, vz (NED, float).
template <typename Message>
void setPositionVelocityNed(const Eigen::Vector3d& p_ned, const Eigen::Vector3d& v_ned, Message& m) noexcept {
  m.x = f(p_ned.x());
  m.y = f(p_ned.y());
  m.z = f(p_ned.z());
  m.vx = f(v_ned.x());
  m.vy = f(v_ned.y());
  m.vz = f(v_ned.z());
}
}  // namespace

Eigen::Vector3d fromEnu(const Eigen::Vector3d& v) noexcept {
  return {v.y(), v.x(), -v.z()};
}
Eigen::Vector3d toEnu(const Eigen::Vector3d& v) noexcept {
  return {v.y(), v.x(), -v.z()};
}

double wrapAngle(double a) noexcept {
  if (!std::isfinite(a)) return a;
  a = std::remainder(a, 2.0 * std::numbers::pi);  // [-pi, pi]
  return a <= -std::numbers::pi ? a + 2.0 * std::numbers::pi : a;
}
double yawFromEnu(double yaw) noexcept {
  return wrapAngle(std::numbers::pi / 2.0 - yaw);
}
double yawToEnu(double yaw) noexcept {
  return wrapAngle(std::numbers::pi / 2.0 - yaw);
}
double yawRateFromEnu(double r) noexcept {
  return -r;
}
double yawRateToEnu(double r) noexcept {
  return -r;
}

Eigen::Quaterniond attitudeFromEnu(const Eigen::Quaterniond& q) noexcept {
  return (qNedEnu() * q * qFluFrd()).normalized();
}
Eigen::Quaterniond attitudeToEnu(const Eigen::Quaterniond& q) noexcept {
  return (qNedEnu().conjugate() * q * qFluFrd().conjugate()).normalized();
}
Eigen::Vector3d bodyRatesFromFlu(const Eigen::Vector3d& w) noexcept {
  return {w.x(), -w.y(), -w.z()};
}
Eigen::Vector3d bodyRatesToFlu(const Eigen::Vector3d& w) noexcept {
  return {w.x(), -w.y(), -w.z()};
}

mavlink::SetPositionTargetLocalNed toMavlink(const Setpoint& sp, std::uint8_t target_system,
                                             std::uint8_t target_component) noexcept {
  mavlink::SetPositionTargetLocalNed m;
  setPositionVelocityNed(fromEnu(sp.p_W), fromEnu(sp.v_W), m);
  m.yaw = f(yawFromEnu(sp.yaw_rad));
  m.yaw_rate = f(yawRateFromEnu(sp.yaw_rate_radps));
  // Acceleration as feed-forward (bit 9, FORCE_SET, clear: afx..afz are accelerations);
  // ArduCopter's GUIDED takes position, velocity and acceleration together
  // (set_destination_posvelaccel), PX4's offboard likewise.
  const Eigen::Vector3d a_ned = fromEnu(sp.a_W);
  m.afx = f(a_ned.x());
  m.afy = f(a_ned.y());
  m.afz = f(a_ned.z());
  m.type_mask = 0;
  m.coordinate_frame = mavlink::kFrameLocalNed;
  m.target_system = target_system;
  m.target_component = target_component;
  return m;
}

Setpoint fromMavlink(const mavlink::PositionTarget& m) noexcept {
  Setpoint sp;
  const auto mask = m.type_mask;
  if ((mask & mavlink::kIgnorePosition) == 0) sp.p_W = toEnu({m.x, m.y, m.z});
  if ((mask & mavlink::kIgnoreVelocity) == 0) sp.v_W = toEnu({m.vx, m.vy, m.vz});
  if ((mask & mavlink::kIgnoreAccel) == 0 && (mask & mavlink::kForceSetpoint) == 0)
    sp.a_W = toEnu({m.afx, m.afy, m.afz});
  if ((mask & mavlink::kIgnoreYaw) == 0) sp.yaw_rad = yawToEnu(m.yaw);
  if ((mask & mavlink::kIgnoreYawRate) == 0) sp.yaw_rate_radps = yawRateToEnu(m.yaw_rate);
  return sp;
}

VehicleState fromMavlink(const mavlink::LocalPositionNed& pos,
                         const mavlink::AttitudeQuaternion& att) noexcept {
  VehicleState s;
  s.p_W_B = toEnu({pos.x, pos.y, pos.z});
  s.v_W = toEnu({pos.vx, pos.vy, pos.vz});
  Eigen::Quaterniond q(att.q1, att.q2, att.q3, att.q4);
  if (q.norm() > 1e-6 && std::isfinite(q.norm())) s.q_W_B = attitudeToEnu(q.normalized());
  s.omega_B = bodyRatesToFlu({att.rollspeed, att.pitchspeed, att.yawspeed});
  return s;
}

mavlink::LocalPositionNed localPositionFromState(const VehicleState& s) noexcept {
  mavlink::LocalPositionNed m;
  setPositionVelocityNed(fromEnu(s.p_W_B), fromEnu(s.v_W), m);
  return m;
}

mavlink::AttitudeQuaternion attitudeFromState(const VehicleState& s) noexcept {
  mavlink::AttitudeQuaternion m;
  const Eigen::Quaterniond q = attitudeFromEnu(s.q_W_B);
  m.q1 = f(q.w());
  m.q2 = f(q.x());
  m.q3 = f(q.y());
  m.q4 = f(q.z());
  const Eigen::Vector3d w = bodyRatesFromFlu(s.omega_B);
  m.rollspeed = f(w.x());
  m.pitchspeed = f(w.y());
  m.yawspeed = f(w.z());
  return m;
}

}  // namespace snbv::ned
