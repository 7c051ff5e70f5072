#pragma once
// A kinematic vehicle double behind the emulated autopilot's VehiclePort.
#include <algorithm>
#include <cmath>
#include <cstdint>

#include "snbv/sim_autopilot/vehicle_port.hpp"

namespace snbv::testing {

// Kinematic multirotor double: first-order tracking of the commanded position plus the
// velocity feed-forward, 5 m/s limit, ground at z = 0.
class FakeVehicle final : public sim::VehiclePort {
 public:
  void command(const Setpoint& sp) noexcept override {
    last = sp;
    ++commands;
    all_finite = all_finite && sp.p_W.allFinite() && sp.v_W.allFinite() && std::isfinite(sp.yaw_rad);
  }
  [[nodiscard]] VehicleState state() const noexcept override { return s; }
  bool setArmed(bool armed) noexcept override {
    s.armed = armed;
    return true;
  }
  void step(double dt) {
    if (!s.armed || commands == 0) {
      s.v_W.setZero();
      return;
    }
    Eigen::Vector3d v = last.v_W + 2.0 * (last.p_W - s.p_W_B);
    if (v.norm() > 5.0) v *= 5.0 / v.norm();
    s.v_W = v;
    s.p_W_B += v * dt;
    if (s.p_W_B.z() < 0.0) {
      s.p_W_B.z() = 0.0;
      s.v_W.z() = std::max(0.0, s.v_W.z());
    }
    s.q_W_B = Eigen::Quaterniond(Eigen::AngleAxisd(last.yaw_rad, Eigen::Vector3d::UnitZ()));
  }
  VehicleState s;
  Setpoint last;
  std::uint64_t commands = 0;
  bool all_finite = true;
};

}  // namespace snbv::testing
