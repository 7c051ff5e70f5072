#pragma once
// The control thread: the autopilot link's cycle, the active trajectory sampled into
// setpoints (or a hold), the onboard-fault hold, and the link's counters (service.hpp:
// the topology). The link is this thread's alone.

#include <memory>

#include "service_state.hpp"
#include "snbv/firmware_bridge/autopilot_link.hpp"
#include "snbv/firmware_bridge/dronecan_transport.hpp"

namespace snbv::service_detail {

class ControlLoop {
 public:
  /// `pose_sink`: where the link puts the autopilot's poses (null: nowhere).
  ControlLoop(ServiceState& s, PoseSampleSink* pose_sink);
  /// The thread's body: until stop_all.
  void run() noexcept;

 private:
  /// The link's cycle and state; a vehicle state to planning and telemetry.
  LinkState spinLink() noexcept;
  /// A new trajectory from planning, unless made before the last hold.
  void takePlan(LinkState ls) noexcept;
  /// An onboard fault (a thread stuck): the first thing sent is a hold where the vehicle
  /// is, and no trajectory is flown until every thread is alive again.
  void superviseHealth(TimePoint now) noexcept;
  /// The trajectory's setpoint now, or a hold (at its end, where the vehicle is).
  void fly(TimePoint now) noexcept;
  /// The link's statistics into the counter cells.
  void storeLinkCounters(TimePoint now) noexcept;
  /// STATUSTEXT for the ground station when the mission's mode or target changes (the
  /// link rate-limits them). No allocation.
  void announce() noexcept;
  void send(const Setpoint& sp, bool is_hold) noexcept;

  ServiceState& s_;
  std::unique_ptr<DroneCanTransport> can_transport_;  // when deps give a CAN bus, not a transport
  AutopilotLink link_;
  const ActivePlan* active_ = nullptr;
  bool has_state_ = false;
  VehicleState state_{};
  Setpoint hold_{};
  bool has_hold_ = false;
  std::uint64_t epoch_ = 0;
  LinkState previous_ = LinkState::kDown;
  bool failure_hold_ = false;
  std::uint8_t last_mode_ = 0;
  std::size_t last_target_ = 0;
};

}  // namespace snbv::service_detail
