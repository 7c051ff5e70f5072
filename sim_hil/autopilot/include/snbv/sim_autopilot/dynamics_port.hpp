#pragma once
/// DynamicsPort: the SIL multirotor (`sim::VehicleDynamics`) as the emulated autopilot's
/// `VehiclePort`. The autopilot's position/velocity/yaw targets go to setSetpoint(); the
/// state comes back with the arming flag of this port.
///
/// The dynamics model has no ground contact and no idle motors: "disarmed" means the
/// vehicle settles onto the ground below the point where it was disarmed (a gentle
/// position-controlled descent, not a fall: after a landing it is centimetres above it)
/// and stays there; commands are ignored until it is armed again. Start a ground take-off with the vehicle
/// at the ground height (the autopilot's `ground_z_m`).
///
/// Does not advance the dynamics (the caller or the LockstepLoop does). Single-threaded,
/// allocation-free, O(1).

#include <cstdint>

#include "snbv/sim_autopilot/vehicle_port.hpp"
#include "snbv/sim_hil/vehicle_dynamics.hpp"

namespace snbv::sim {

class DynamicsPort final : public VehiclePort {
 public:
  /// `dynamics` outlives the port; `ground_z_m` is the ground height in W. The vehicle
  /// starts disarmed holding its current pose; the autopilot arms it (also for an airborne
  /// start).
  explicit DynamicsPort(VehicleDynamics& dynamics, double ground_z_m = 0.0) noexcept;

  /// Forwarded to VehicleDynamics::setSetpoint() while armed; ignored (counted) while disarmed.
  void command(const Setpoint& sp) noexcept override;
  /// The dynamics' state with this port's arming flag.
  [[nodiscard]] VehicleState state() const noexcept override;
  /// Always accepted. Disarming puts the vehicle down below where it is (current yaw).
  bool setArmed(bool armed) noexcept override;

  /// The setpoint the dynamics fly now (the last command, or the hold while disarmed).
  [[nodiscard]] const Setpoint& flown() const noexcept { return flown_; }
  [[nodiscard]] bool armed() const noexcept { return armed_; }
  [[nodiscard]] std::uint64_t commands() const noexcept { return commands_; }
  [[nodiscard]] std::uint64_t ignoredWhileDisarmed() const noexcept { return ignored_; }
  [[nodiscard]] VehicleDynamics& dynamics() noexcept { return dynamics_; }

 private:
  void holdAt(double z_m) noexcept;

  VehicleDynamics& dynamics_;
  double ground_z_m_;
  bool armed_ = false;
  Setpoint flown_{};
  std::uint64_t commands_ = 0;
  std::uint64_t ignored_ = 0;
};

}  // namespace snbv::sim
