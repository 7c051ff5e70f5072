#include "snbv/sim_autopilot/dynamics_port.hpp"

#include <cmath>

namespace snbv::sim {

DynamicsPort::DynamicsPort(VehicleDynamics& dynamics, double ground_z_m) noexcept
    : dynamics_(dynamics), ground_z_m_(ground_z_m) {
  holdAt(dynamics.state().p_W_B.z());
}

void DynamicsPort::holdAt(double z_m) noexcept {
  const VehicleState& s = dynamics_.state();
  const Eigen::Matrix3d R = s.q_W_B.toRotationMatrix();
  flown_ = Setpoint{};
  flown_.stamp = s.stamp;
  flown_.p_W = s.p_W_B;
  flown_.p_W.z() = z_m;
  flown_.yaw_rad = std::atan2(R(1, 0), R(0, 0));
  dynamics_.setSetpoint(flown_);
}

void DynamicsPort::command(const Setpoint& sp) noexcept {
  if (!armed_) {
    ++ignored_;
    return;
  }
  ++commands_;
  flown_ = sp;
  dynamics_.setSetpoint(sp);
}

VehicleState DynamicsPort::state() const noexcept {
  VehicleState s = dynamics_.state();
  s.armed = armed_;
  return s;
}

bool DynamicsPort::setArmed(bool armed) noexcept {
  if (armed == armed_) return true;
  armed_ = armed;
  if (!armed_) holdAt(ground_z_m_);
  return true;
}

}  // namespace snbv::sim
