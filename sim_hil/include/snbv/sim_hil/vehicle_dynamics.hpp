#pragma once
/// The simulated multirotor: a rigid body (mass, inertia, linear drag) lifted by four
/// rotors in X configuration whose thrust follows its command with a first-order lag
/// (motor time constant) within thrust limits, integrated at a fixed rate (500 Hz by
/// default), and flown by a cascaded controller like an autopilot's: position → velocity
/// → acceleration/attitude → body rates → motor thrusts. It tracks `snbv::Setpoint`s
/// (position, velocity feed-forward, yaw, yaw-rate feed-forward; W = ENU) and exposes
/// `snbv::VehicleState`. The camera rides on the body at a configurable extrinsic, so
/// roll and pitch from acceleration appear in the images.
///
/// The autopilot emulator drives this class: setSetpoint() from the setpoints it receives,
/// advanceTo() with simulated time, state() for the odometry it sends back.
///
/// Single-threaded, deterministic (no randomness, fixed step), no heap allocation.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>

#include "snbv/common/clock.hpp"
#include "snbv/msgs/vehicle.hpp"
#include "snbv/sim_hil/camera_mount.hpp"

namespace snbv::sim {

/// Physical vehicle (defaults: a 1.5 kg, 450 mm quadrotor).
struct MultirotorParams {
  double mass_kg = 1.5;
  Eigen::Vector3d inertia_kgm2{0.029, 0.029, 0.055};  ///< principal moments about B's x, y, z
  double arm_length_m = 0.225;                        ///< centre to rotor
  double motor_time_constant_s = 0.03;                ///< first-order thrust lag
  double max_thrust_per_motor_n = 9.0;                ///< 4 × 9 N ≈ 2.4 × weight
  double min_thrust_per_motor_n = 0.3;                ///< idle
  double yaw_moment_per_thrust_m = 0.016;             ///< rotor drag torque / thrust
  double linear_drag_n_per_mps = 0.3;                 ///< F_drag = −c·v
  double angular_drag_nm_per_radps = 0.003;           ///< τ_drag = −c·ω
};

/// Autopilot-like cascaded controller. The saturations play the role of an autopilot's
/// own speed/acceleration/yaw-rate parameters; by default they are the paper's Table 1.
struct AutopilotGains {
  double position_p_1ps = 2.0;   ///< v_cmd = v_ff + K_p·(p_sp − p) near the target (sqrt law far)
  double brake_fraction = 0.75;  ///< far from the target, brake at this × max_acceleration
  double velocity_p_1ps = 5.0;   ///< a_cmd = K_v·(v_cmd − v) + K_i·∫(v_cmd − v)
  double velocity_i_1ps2 = 0.4;
  double velocity_i_limit_mps2 = 0.5;
  double attitude_p_1ps = 9.0;  ///< ω_cmd = −K_R·e_R + feed-forward
  double rate_p_1ps = 25.0;     ///< α_cmd = K_ω·(ω_cmd − ω)
  double max_tilt_rad = 0.6;
  double max_velocity_mps = 0.8;                   ///< autopilot's speed limit (Table 1)
  double max_acceleration_mps2 = 0.8;              ///< autopilot's acceleration limit (Table 1)
  double max_yaw_rate_radps = 0.7853981633974483;  ///< autopilot's yaw-rate limit (Table 1)
};

/// The limits the flown state is checked against: the onboard side's (paper, Table 1). The
/// vehicle model does not know the planner; whoever sets up a run copies them from the
/// onboard configuration (snbv::sim::dynamicsFor, mission_runner.hpp).
struct CheckedLimits {
  double max_velocity_mps = 0.8;
  double max_acceleration_mps2 = 0.8;
  double max_yaw_rate_radps = 0.7853981633974483;  ///< π/4
};

struct DynamicsConfig {
  MultirotorParams vehicle;
  AutopilotGains autopilot;
  double rate_hz = 500.0;  ///< integration and control rate (≥ 200 Hz)
  /// Camera optical frame C in the body frame B (default: 10 cm ahead, level).
  Eigen::Isometry3d T_B_C = cameraMount(Eigen::Vector3d(0.1, 0.0, 0.0), 0.0);
  CheckedLimits limits;           ///< the onboard side's limits (Table 1), checked on the flown state
  double limit_tolerance = 0.05;  ///< exceedance is reported above limit × (1 + tolerance)
};

/// What the flown state did against `DynamicsConfig::limits`.
struct LimitReport {
  double max_speed_mps = 0.0;
  double max_acceleration_mps2 = 0.0;  ///< |dv/dt| of the body (gravity excluded)
  double max_yaw_rate_radps = 0.0;
  std::uint64_t speed_exceeded_steps = 0;
  std::uint64_t acceleration_exceeded_steps = 0;
  std::uint64_t yaw_rate_exceeded_steps = 0;
  TimePoint first_exceeded{TimePoint::max()};    ///< when a limit was first exceeded
  TimePoint max_acceleration_at{};               ///< when max_acceleration_mps2 was reached
  std::uint64_t acceleration_exceeded_runs = 0;  ///< separate stretches of exceeded acceleration

  [[nodiscard]] bool exceeded() const noexcept {
    return speed_exceeded_steps + acceleration_exceeded_steps + yaw_rate_exceeded_steps > 0;
  }
};

class VehicleDynamics {
 public:
  /// Hovering (armed, motors at hover thrust) at p_W with heading yaw_rad at time `start`;
  /// the setpoint holds that pose until setSetpoint() is called.
  VehicleDynamics(const DynamicsConfig& config, const Eigen::Vector3d& p_W, double yaw_rad,
                  TimePoint start = TimePoint{}) noexcept;

  /// The setpoint flown from now on. Non-finite values are rejected (counted; the previous
  /// setpoint stays).
  void setSetpoint(const Setpoint& setpoint) noexcept;

  /// Integrates in fixed steps of 1/rate_hz until the state time reaches t (the last step may
  /// end past t by less than a step; state().stamp says when). O(steps), no allocation.
  void advanceTo(TimePoint t) noexcept;
  /// One integration step.
  void step() noexcept;

  [[nodiscard]] const VehicleState& state() const noexcept { return state_; }
  [[nodiscard]] Eigen::Vector3d acceleration_W() const noexcept { return accel_W_; }
  [[nodiscard]] Eigen::Isometry3d T_W_B() const noexcept;
  /// The camera's optical frame in W at the state's time (body attitude included).
  [[nodiscard]] Eigen::Isometry3d T_W_C() const noexcept { return T_W_B() * config_.T_B_C; }
  [[nodiscard]] const Eigen::Vector4d& motorThrusts_n() const noexcept { return thrust_; }
  [[nodiscard]] const LimitReport& limits() const noexcept { return report_; }
  [[nodiscard]] std::uint64_t rejectedSetpoints() const noexcept { return rejected_; }
  [[nodiscard]] const DynamicsConfig& config() const noexcept { return config_; }
  [[nodiscard]] Duration stepDuration() const noexcept { return step_; }

 private:
  Eigen::Vector4d control() noexcept;  // motor thrust commands for the current state

  DynamicsConfig config_;
  Duration step_;
  double dt_s_;
  VehicleState state_;
  Setpoint setpoint_;
  Eigen::Vector4d thrust_ = Eigen::Vector4d::Zero();
  Eigen::Vector3d accel_W_ = Eigen::Vector3d::Zero();
  bool accel_was_over_ = false;  ///< the previous step exceeded the acceleration limit
  Eigen::Vector3d vel_integral_ = Eigen::Vector3d::Zero();
  Eigen::Matrix4d mixer_inv_ = Eigen::Matrix4d::Identity();  // [T, τx, τy, τz] → motor thrusts
  LimitReport report_;
  std::uint64_t rejected_ = 0;
};

}  // namespace snbv::sim
