#pragma once
/// VehiclePort: what the emulated autopilot needs from the simulated vehicle. The SIL
/// vehicle dynamics implement it (an adapter over snbv/sim_hil/vehicle_dynamics.hpp);
/// tests use a kinematic double. Everything in W (ENU), body FLU, SI units.

#include "snbv/msgs/vehicle.hpp"

namespace snbv::sim {

class VehiclePort {
 public:
  virtual ~VehiclePort() = default;
  /// The position/velocity/yaw target the vehicle's controllers track from now on.
  /// Called by the autopilot once per spin while armed; values are always finite.
  virtual void command(const Setpoint& sp) noexcept = 0;
  /// The vehicle's current state.
  [[nodiscard]] virtual VehicleState state() const noexcept = 0;
  /// Motors on or off; false if the vehicle refuses.
  virtual bool setArmed(bool armed) noexcept = 0;
};

}  // namespace snbv::sim
