#include "snbv/sim_hil/vehicle_dynamics.hpp"

#include <algorithm>
#include <cmath>

namespace snbv::sim {

namespace {

constexpr double kGravity_mps2 = 9.80665;

Eigen::Vector3d vee(const Eigen::Matrix3d& S) {
  return {S(2, 1), S(0, 2), S(1, 0)};
}

Eigen::Vector3d clampNorm(const Eigen::Vector3d& v, double max) {
  const double n = v.norm();
  return n > max && n > 0.0 ? Eigen::Vector3d(v * (max / n)) : v;
}

bool finite(const Eigen::Vector3d& v) {
  return v.allFinite();
}

}  // namespace

VehicleDynamics::VehicleDynamics(const DynamicsConfig& config, const Eigen::Vector3d& p_W, double yaw_rad,
                                 TimePoint start) noexcept
    : config_(config), step_(fromSeconds(1.0 / std::max(config.rate_hz, 1.0))), dt_s_(toSeconds(step_)) {
  state_.stamp = start;
  state_.p_W_B = p_W;
  state_.q_W_B = Eigen::Quaterniond(Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()));
  state_.armed = true;
  setpoint_.stamp = start;
  setpoint_.p_W = p_W;
  setpoint_.yaw_rad = yaw_rad;
  const MultirotorParams& v = config_.vehicle;
  thrust_.setConstant(v.mass_kg * kGravity_mps2 / 4.0);
  // Rotors in X: 0 front-right (CCW), 1 rear-left (CCW), 2 front-left (CW), 3 rear-right (CW).
  const double a = v.arm_length_m / std::sqrt(2.0);
  const double x[4] = {a, -a, a, -a}, y[4] = {-a, a, a, -a}, spin[4] = {1, 1, -1, -1};
  Eigen::Matrix4d mixer;
  for (int i = 0; i < 4; ++i) {
    mixer(0, i) = 1.0;
    mixer(1, i) = y[i];   // roll torque about x
    mixer(2, i) = -x[i];  // pitch torque about y
    mixer(3, i) = spin[i] * v.yaw_moment_per_thrust_m;
  }
  mixer_inv_ = mixer.inverse();
}

void VehicleDynamics::setSetpoint(const Setpoint& sp) noexcept {
  if (!finite(sp.p_W) || !finite(sp.v_W) || !finite(sp.a_W) || !std::isfinite(sp.yaw_rad) ||
      !std::isfinite(sp.yaw_rate_radps)) {
    ++rejected_;
    return;
  }
  setpoint_ = sp;
}

Eigen::Isometry3d VehicleDynamics::T_W_B() const noexcept {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = state_.q_W_B.toRotationMatrix();
  T.translation() = state_.p_W_B;
  return T;
}

Eigen::Vector4d VehicleDynamics::control() noexcept {
  const AutopilotGains& g = config_.autopilot;
  const MultirotorParams& veh = config_.vehicle;
  const Eigen::Matrix3d R = state_.q_W_B.toRotationMatrix();

  // Position → velocity: a square-root controller (as ArduPilot's), linear near the target
  // and braking at most at the deceleration it allows far from it, saturated at the speed limit.
  const Eigen::Vector3d e_p = setpoint_.p_W - state_.p_W_B;
  const double e = e_p.norm();
  const double kp = g.position_p_1ps, a_brake = g.brake_fraction * g.max_acceleration_mps2;
  const double linear = a_brake / (kp * kp);
  const double v_corr = e <= linear ? kp * e : std::sqrt(2.0 * a_brake * (e - 0.5 * linear));
  const Eigen::Vector3d v_cmd =
      clampNorm(setpoint_.v_W + (e > 0.0 ? Eigen::Vector3d(e_p * (v_corr / e)) : Eigen::Vector3d::Zero()),
                g.max_velocity_mps);
  // Velocity → acceleration (PI, saturated; the integral only grows while unsaturated).
  const Eigen::Vector3d e_v = v_cmd - state_.v_W;
  const Eigen::Vector3d a_raw = setpoint_.a_W + g.velocity_p_1ps * e_v + vel_integral_;
  if (a_raw.norm() < g.max_acceleration_mps2) {
    vel_integral_ = clampNorm(vel_integral_ + g.velocity_i_1ps2 * e_v * dt_s_, g.velocity_i_limit_mps2);
  }
  const Eigen::Vector3d a_cmd = clampNorm(a_raw, g.max_acceleration_mps2);

  // Acceleration → thrust direction and collective thrust (drag compensated).
  Eigen::Vector3d f_des =
      veh.mass_kg * (a_cmd + Eigen::Vector3d(0, 0, kGravity_mps2)) + veh.linear_drag_n_per_mps * state_.v_W;
  f_des.z() = std::max(f_des.z(), 0.1 * veh.mass_kg * kGravity_mps2);
  const double tilt_max_tan = std::tan(g.max_tilt_rad);
  const double horizontal = f_des.head<2>().norm();
  if (horizontal > tilt_max_tan * f_des.z()) f_des.head<2>() *= tilt_max_tan * f_des.z() / horizontal;
  const Eigen::Vector3d z_des = f_des.normalized();
  const double collective = f_des.dot(R.col(2));

  // Desired attitude from the thrust direction and the yaw setpoint.
  const Eigen::Vector3d x_c(std::cos(setpoint_.yaw_rad), std::sin(setpoint_.yaw_rad), 0.0);
  Eigen::Vector3d y_des = z_des.cross(x_c);
  if (y_des.norm() < 1e-6) y_des = R.col(1);
  y_des.normalize();
  Eigen::Matrix3d R_des;
  R_des.col(0) = y_des.cross(z_des);
  R_des.col(1) = y_des;
  R_des.col(2) = z_des;

  // Attitude → body rates (geometric attitude error), yaw rate saturated.
  const Eigen::Vector3d e_R = 0.5 * vee(R_des.transpose() * R - R.transpose() * R_des);
  Eigen::Vector3d omega_cmd =
      -g.attitude_p_1ps * e_R + R.transpose() * Eigen::Vector3d(0, 0, setpoint_.yaw_rate_radps);
  // Yaw rate in W is ω's world z component: limit it there.
  Eigen::Vector3d omega_W = R * omega_cmd;
  omega_W.z() = std::clamp(omega_W.z(), -g.max_yaw_rate_radps, g.max_yaw_rate_radps);
  omega_cmd = R.transpose() * omega_W;

  // Rates → torques (with the gyroscopic term), then the mixer.
  const Eigen::Vector3d J = veh.inertia_kgm2;
  const Eigen::Vector3d alpha = g.rate_p_1ps * (omega_cmd - state_.omega_B);
  const Eigen::Vector3d Jw = J.cwiseProduct(state_.omega_B);
  const Eigen::Vector3d torque = J.cwiseProduct(alpha) + state_.omega_B.cross(Jw);
  // Mixer with yaw last (as autopilots do): thrust, roll and pitch first, then as much of the
  // yaw torque as the motors' range leaves.
  Eigen::Vector4d cmd = mixer_inv_ * Eigen::Vector4d(collective, torque.x(), torque.y(), 0.0);
  for (int i = 0; i < 4; ++i)
    cmd[i] = std::clamp(cmd[i], veh.min_thrust_per_motor_n, veh.max_thrust_per_motor_n);
  const Eigen::Vector4d yaw = mixer_inv_.col(3) * torque.z();
  double scale = 1.0;
  for (int i = 0; i < 4; ++i) {
    if (yaw[i] > 0.0) scale = std::min(scale, (veh.max_thrust_per_motor_n - cmd[i]) / yaw[i]);
    if (yaw[i] < 0.0) scale = std::min(scale, (veh.min_thrust_per_motor_n - cmd[i]) / yaw[i]);
  }
  return cmd + std::max(scale, 0.0) * yaw;
}

void VehicleDynamics::step() noexcept {
  const MultirotorParams& veh = config_.vehicle;
  const Eigen::Vector4d cmd = control();
  // Motors: first-order lag, exact for a command held over the step.
  const double k = 1.0 - std::exp(-dt_s_ / std::max(veh.motor_time_constant_s, 1e-6));
  thrust_ += k * (cmd - thrust_);

  const double a = veh.arm_length_m / std::sqrt(2.0);
  const Eigen::Vector4d& T = thrust_;
  const Eigen::Vector3d torque(a * (-T[0] + T[1] + T[2] - T[3]), -a * (T[0] - T[1] + T[2] - T[3]),
                               veh.yaw_moment_per_thrust_m * (T[0] + T[1] - T[2] - T[3]));
  const Eigen::Matrix3d R = state_.q_W_B.toRotationMatrix();
  const Eigen::Vector3d force = R.col(2) * T.sum() - Eigen::Vector3d(0, 0, veh.mass_kg * kGravity_mps2) -
                                veh.linear_drag_n_per_mps * state_.v_W;
  accel_W_ = force / veh.mass_kg;
  const Eigen::Vector3d J = veh.inertia_kgm2;
  const Eigen::Vector3d w = state_.omega_B;
  const Eigen::Vector3d alpha =
      (torque - w.cross(J.cwiseProduct(w)) - veh.angular_drag_nm_per_radps * w).cwiseQuotient(J);

  // Semi-implicit Euler; the attitude by the exact exponential of the new rate.
  state_.v_W += accel_W_ * dt_s_;
  state_.p_W_B += state_.v_W * dt_s_;
  state_.omega_B += alpha * dt_s_;
  const Eigen::Vector3d dtheta = state_.omega_B * dt_s_;
  const double angle = dtheta.norm();
  if (angle > 0.0) state_.q_W_B = state_.q_W_B * Eigen::Quaterniond(Eigen::AngleAxisd(angle, dtheta / angle));
  state_.q_W_B.normalize();
  state_.stamp += step_;

  // Limits of the onboard side (Table 1) against the flown state.
  const CheckedLimits& lim = config_.limits;
  const double tol = 1.0 + config_.limit_tolerance;
  const double speed = state_.v_W.norm();
  const double accel = accel_W_.norm();
  const double yaw_rate = std::abs((state_.q_W_B * state_.omega_B).z());
  report_.max_speed_mps = std::max(report_.max_speed_mps, speed);
  if (accel > report_.max_acceleration_mps2) {
    report_.max_acceleration_mps2 = accel;
    report_.max_acceleration_at = state_.stamp;
  }
  report_.max_yaw_rate_radps = std::max(report_.max_yaw_rate_radps, yaw_rate);
  const bool over_v = speed > lim.max_velocity_mps * tol;
  const bool over_a = accel > lim.max_acceleration_mps2 * tol;
  const bool over_y = yaw_rate > lim.max_yaw_rate_radps * tol;
  report_.speed_exceeded_steps += over_v;
  report_.acceleration_exceeded_runs += over_a && !accel_was_over_;
  accel_was_over_ = over_a;
  report_.acceleration_exceeded_steps += over_a;
  report_.yaw_rate_exceeded_steps += over_y;
  if ((over_v || over_a || over_y) && report_.first_exceeded == TimePoint::max()) {
    report_.first_exceeded = state_.stamp;
  }
}

void VehicleDynamics::advanceTo(TimePoint t) noexcept {
  while (state_.stamp < t) step();
}

}  // namespace snbv::sim
