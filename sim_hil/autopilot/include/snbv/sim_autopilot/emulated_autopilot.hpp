#pragma once
/// EmulatedAutopilot: an ArduPilot-GUIDED-like autopilot for SIL that speaks exactly the
/// frames of the real link (DroneCAN node, MAVLink 2 in uavcan.tunnel.Targetted; CAN.md).
///
/// Behaviour:
///  - DO_SET_MODE (GUIDED 4, LAND 9, BRAKE 17, STABILIZE 0), ARM_DISARM (arming in GUIDED
///    only; disarming only on the ground unless forced with 21196), NAV_TAKEOFF (armed,
///    GUIDED, on the ground), NAV_LAND — each answered with COMMAND_ACK.
///  - SET_POSITION_TARGET_LOCAL_NED: position, velocity and yaw targets forwarded to the
///    vehicle port (NED→ENU through snbv::ned). Rejected and counted while disarmed (with a
///    rate-limited STATUSTEXT), outside GUIDED, for a wrong target/frame or non-finite
///    values: nothing bad reaches the vehicle.
///  - Velocity targets time out after `guided_timeout_s` (GUID_TIMEOUT, 3 s): the vehicle
///    then holds.
///  - Failsafe: armed in GUIDED and the companion silent (no valid MAVLink message: its
///    HEARTBEAT, setpoints, commands) for `companion_timeout_s` (1 s), or — once it streams
///    and `setpoint_failsafe` is on — its setpoints stop for that long → BRAKE (hold) for
///    `failsafe_hold_s`, then LAND; reported with STATUSTEXT and in HEARTBEAT (custom mode,
///    MAV_STATE_CRITICAL). Setting GUIDED again ends the failsafe hold.
///  - Reports LOCAL_POSITION_NED and ATTITUDE_QUATERNION at `telemetry_rate_hz`,
///    HEARTBEAT, SYS_STATUS, NodeStatus and ArmingStatus at 1 Hz; asks the companion for
///    GetNodeInfo once it sees its NodeStatus.
/// Time from the injected Clock; single-threaded; spinOnce() is allocation-free.

#include <cstdint>

#include "snbv/common/clock.hpp"
#include "snbv/firmware_bridge/can_bus.hpp"
#include "snbv/firmware_bridge/dronecan_node.hpp"
#include "snbv/firmware_bridge/mavlink.hpp"
#include "snbv/sim_autopilot/vehicle_port.hpp"

namespace snbv::sim {

struct AutopilotConfig {
  int node_id = 10;            ///< our DroneCAN node id
  int companion_node_id = 42;  ///< the companion's DroneCAN node id
  int serial_id = -1;          ///< tunnel serial_id
  int sysid = 1;               ///< our MAVLink system/component
  int compid = 1;
  int companion_sysid = 1;  ///< the companion's MAVLink system/component
  int companion_compid = 191;
  double telemetry_rate_hz = 20.0;   ///< LOCAL_POSITION_NED + ATTITUDE_QUATERNION
  double status_rate_hz = 1.0;       ///< HEARTBEAT, SYS_STATUS, NodeStatus, ArmingStatus
  double guided_timeout_s = 3.0;     ///< GUID_TIMEOUT: velocity targets expire
  double companion_timeout_s = 1.0;  ///< heartbeat / setpoint loss → failsafe
  bool setpoint_failsafe = true;     ///< also fail safe when a running setpoint stream stops
  double failsafe_hold_s = 3.0;      ///< hold this long, then land
  double land_speed_mps = 0.5;       ///< descent rate in LAND
  double land_flare_m = 0.3;         ///< below this height the descent rate tapers to zero at the ground
  double ground_z_m = 0.0;           ///< ground height in W
  double landed_tolerance_m = 0.1;   ///< within this of the ground and slow: landed
  /// Start in flight: armed in GUIDED, holding where the vehicle is at the first spin (like
  /// a SITL started airborne; SIL missions begin hovering at the scene's start pose). The
  /// companion watchdog runs from that first spin.
  bool airborne_start = false;
};

enum class CopterMode : std::uint32_t { kStabilize = 0, kGuided = 4, kLand = 9, kBrake = 17 };
enum class Failsafe : std::uint8_t { kNone, kHold, kLand };

struct AutopilotStats {
  std::uint64_t setpoints_accepted = 0;
  std::uint64_t setpoints_rejected_disarmed = 0;
  std::uint64_t setpoints_rejected_mode = 0;
  std::uint64_t setpoints_invalid = 0;  ///< wrong target or frame, non-finite values
  std::uint64_t velocity_timeouts = 0;
  std::uint64_t failsafes = 0;
  std::uint64_t commands = 0;
  std::uint64_t commands_denied = 0;
  std::uint64_t companion_heartbeats = 0;
  std::uint64_t mavlink_foreign = 0;
  std::uint64_t telemetry_sent = 0;
  std::uint64_t vehicle_commands = 0;  ///< setpoints handed to the vehicle port
};

class EmulatedAutopilot {
 public:
  /// `bus`, `clock` and `vehicle` outlive the autopilot.
  EmulatedAutopilot(const AutopilotConfig& config, CanBus& bus, const Clock& clock,
                    VehiclePort& vehicle) noexcept;

  /// One autopilot cycle: receive, run the mode logic, command the vehicle, report.
  void spinOnce() noexcept;

  [[nodiscard]] CopterMode mode() const noexcept { return mode_; }
  [[nodiscard]] bool armed() const noexcept { return armed_; }
  [[nodiscard]] Failsafe failsafe() const noexcept { return failsafe_; }
  /// When the current failsafe began (valid while failsafe() != kNone).
  [[nodiscard]] TimePoint failsafeSince() const noexcept { return failsafe_since_; }
  [[nodiscard]] bool companionIdentified() const noexcept { return companion_identified_; }
  [[nodiscard]] const AutopilotStats& stats() const noexcept { return stats_; }
  [[nodiscard]] const dronecan::DroneCanNode& node() const noexcept { return node_; }
  [[nodiscard]] const mavlink::ParserStats& parserStats() const noexcept { return parser_.stats(); }

 private:
  struct Target {
    Setpoint sp;
    bool use_position = false;
    bool use_velocity = false;
    bool use_yaw = false;
    bool timed_out = false;
  };
  void handleMavlink(const mavlink::Frame& f, TimePoint now) noexcept;
  void handleCommand(const mavlink::CommandLong& c, TimePoint now) noexcept;
  void handleSetpoint(const mavlink::SetPositionTargetLocalNed& m, TimePoint now) noexcept;
  void control(TimePoint now) noexcept;
  void report(TimePoint now) noexcept;
  void enterFailsafe(TimePoint now) noexcept;
  void setMode(CopterMode m) noexcept;
  void text(std::uint8_t severity, const char* message) noexcept;
  void ack(const mavlink::CommandLong& c, std::uint8_t result) noexcept;
  template <typename M>
  void send(const M& m) noexcept;
  [[nodiscard]] std::uint32_t bootMs(TimePoint now) const noexcept;
  [[nodiscard]] Setpoint holdHere(const VehicleState& s) const noexcept;
  [[nodiscard]] bool onGround(const VehicleState& s) const noexcept;

  AutopilotConfig config_;
  const Clock& clock_;
  VehiclePort& vehicle_;
  dronecan::DroneCanNode node_;
  mavlink::Sender tx_;
  mavlink::Parser parser_;
  bool started_ = false;
  TimePoint start_{};
  TimePoint next_telemetry_{};
  TimePoint next_status_{};
  TimePoint next_reject_text_{};
  CopterMode mode_ = CopterMode::kStabilize;
  bool armed_ = false;
  TimePoint armed_at_{};
  Failsafe failsafe_ = Failsafe::kNone;
  TimePoint failsafe_since_{};
  bool companion_hb_seen_ = false;
  TimePoint last_companion_hb_{};
  bool streaming_ = false;
  TimePoint last_setpoint_{};
  bool has_target_ = false;
  Target target_{};
  Setpoint hold_{};
  bool companion_seen_ = false;
  bool node_info_requested_ = false;
  bool companion_identified_ = false;
  AutopilotStats stats_{};
};

}  // namespace snbv::sim
