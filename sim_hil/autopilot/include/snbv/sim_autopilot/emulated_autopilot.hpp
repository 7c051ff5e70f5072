#pragma once
/// EmulatedAutopilot: ArduCopter on its DroneCAN serial port, for SIL, speaking exactly
/// the frames of the real link (DroneCAN node, MAVLink 2 in uavcan.tunnel.Targetted;
/// CAN.md "What ArduPilot really does"). Never kinder than the real one:
///
///  - Tunnel (AP_DroneCAN_serial.cpp): sends with protocol UNDEFINED (255), serial_id =
///    `serial_id` (CAN_D1_UC_S1_IDX), options LOCK_PORT, baudrate = `baudrate`
///    (CAN_D1_UC_S1_BD), and an empty keep-alive transfer when it sent nothing for 500 ms;
///    accepts a transfer only from `companion_node_id` (CAN_D1_UC_S1_NOD) on its serial_id,
///    whatever its protocol or target node; the rest is dropped (counted by the node).
///  - Streams (Copter SRn_* defaults 0 on this port; GCS_Common.cpp set_message_interval):
///    only HEARTBEAT (1 Hz) unasked. COMMAND_LONG MAV_CMD_SET_MESSAGE_INTERVAL sets the
///    interval of LOCAL_POSITION_NED, ATTITUDE_QUATERNION, SYS_STATUS or HEARTBEAT (param2
///    [us]: > 0 interval, 0 the default = off here but 1 Hz for HEARTBEAT, -1 off) and is
///    answered ACCEPTED; other ids FAILED.
///  - Arming (AP_DroneCAN_DNA_Server prearm_check): refused (FAILED, "PreArm: Node N
///    unhealthy!") while the companion's NodeStatus health is not OK; only in GUIDED.
///  - DO_SET_MODE (STABILIZE 0, GUIDED 4, LOITER 5, LAND 9, BRAKE 17), NAV_TAKEOFF (armed,
///    GUIDED, on the ground), NAV_LAND, ARM_DISARM — each answered with COMMAND_ACK.
///    pilotSetMode() is the pilot's mode switch.
///  - SET_POSITION_TARGET_LOCAL_NED only armed and in GUIDED (mode_guided.cpp); else
///    rejected and counted (rate-limited STATUSTEXT while disarmed). Position targets are
///    held until the next one; velocity targets time out after `guided_timeout_s`
///    (GUID_TIMEOUT, 3 s) and the vehicle then holds. Entering GUIDED holds where it is.
///  - No companion-loss failsafe (the GCS failsafe watches SYSID_MYGCS, not the companion).
///    `companion_failsafe` switches one on, as a user's Lua script would: armed in GUIDED
///    and the companion silent (or, with `setpoint_failsafe`, its stream stopped) for
///    `companion_timeout_s` → BRAKE for `failsafe_hold_s`, then LAND.
///  - reboot(): uptime and time_boot_ms restart, every stream is off again; after a
///    watchdog reset in flight ArduPilot keeps its armed state and mode (AP_HAL Util
///    was_watchdog_armed()), which `in_flight` models.
///  - TIMESYNC (GCS_Common.cpp handle_timesync): a request (tc1 = 0) is answered with tc1 =
///    its time since boot in ns (AP_HAL::micros64() * 1000) and ts1 echoed; a message with
///    tc1 already set is ignored. Its clock is the one of time_boot_ms: the injected clock
///    since its start, plus `boot_clock_offset_s`, running `clock_drift_ppm` fast (a real
///    board's crystal), so the companion's clock mapping is tested against a known answer.
///  - HEARTBEAT (unless re-timed), NodeStatus and ArmingStatus at 1 Hz; asks the companion for GetNodeInfo
///    once it sees its NodeStatus.
///
/// The PX4 profile (`profile = kPx4`), on a MAVLink byte stream (UDP or serial: PX4 takes no
/// companion setpoints over DroneCAN), modelled on PX4's offboard docs and source (the
/// facts and where they come from: firmware_bridge/README.md "PX4 offboard"):
///  - HEARTBEAT autopilot MAV_AUTOPILOT_PX4, custom_mode main/sub mode (px4_custom_mode.h):
///    MANUAL, POSCTL (hold), AUTO_LOITER, AUTO_LAND, OFFBOARD.
///  - Streams as PX4's mavlink module in onboard mode (mavlink_main.cpp MAVLINK_MODE_ONBOARD):
///    LOCAL_POSITION_NED 30 Hz, ATTITUDE_QUATERNION 50 Hz, SYS_STATUS and HEARTBEAT 1 Hz
///    unasked; SET_MESSAGE_INTERVAL re-times them (0: that default, -1: off).
///  - Offboard signal: SET_POSITION_TARGET_LOCAL_NED for us, valid, in any mode, at more than
///    `offboard_min_rate_hz` (2 Hz) without a break for `offboard_signal_s` (1 s). DO_SET_MODE
///    OFFBOARD without it is refused (TEMPORARILY_REJECTED, a STATUSTEXT). Setpoints are acted
///    on only armed in OFFBOARD.
///  - In OFFBOARD, no setpoint for `offboard_loss_timeout_s` (COM_OF_LOSS_T, 1 s) → failsafe
///    to POSCTL (COM_OBL_RC_ACT 0, Position mode), holding where it is, shown in HEARTBEAT.
///  - No DroneCAN (no NodeStatus, no unhealthy-node check, no keep-alive), no GUID_TIMEOUT,
///    no NAV_TAKEOFF (answered UNSUPPORTED; PX4 would switch to AUTO_TAKEOFF, not modelled);
///    arming in any mode but AUTO_LAND. `auto_offboard_request` models a pilot holding the
///    RC offboard switch: OFFBOARD is requested every second, under the same rule.
/// Time from the injected Clock; single-threaded; spinOnce() is allocation-free.

#include <array>
#include <cstdint>
#include <memory>

#include "snbv/common/clock.hpp"
#include "snbv/firmware_bridge/can_bus.hpp"
#include "snbv/firmware_bridge/dronecan_node.hpp"
#include "snbv/firmware_bridge/link_transport.hpp"
#include "snbv/firmware_bridge/mavlink.hpp"
#include "snbv/sim_autopilot/vehicle_port.hpp"

namespace snbv::sim {

enum class AutopilotProfile : std::uint8_t { kArduPilot, kPx4 };

struct AutopilotConfig {
  AutopilotProfile profile = AutopilotProfile::kArduPilot;
  int node_id = 10;                 ///< our DroneCAN node id
  int companion_node_id = 42;       ///< the companion's DroneCAN node id
  int serial_id = 0;                ///< CAN_D1_UC_S1_IDX: the tunnel serial_id it sends on and accepts
  std::uint32_t baudrate = 115200;  ///< CAN_D1_UC_S1_BD, sent in the tunnel's baudrate field
  int sysid = 1;                    ///< our MAVLink system/component
  int compid = 1;
  int companion_sysid = 1;  ///< the companion's MAVLink system/component
  int companion_compid = 191;
  double status_rate_hz = 1.0;       ///< HEARTBEAT, NodeStatus, ArmingStatus
  double guided_timeout_s = 3.0;     ///< GUID_TIMEOUT: velocity targets expire
  bool companion_failsafe = false;   ///< a user's script landing on companion loss (ArduPilot has none)
  double companion_timeout_s = 1.0;  ///< heartbeat / setpoint loss → failsafe (companion_failsafe only)
  bool setpoint_failsafe = true;     ///< with companion_failsafe: also when a running setpoint stream stops
  double failsafe_hold_s = 3.0;      ///< hold this long, then land
  double land_speed_mps = 0.5;       ///< descent rate in LAND
  double land_flare_m = 0.3;         ///< below this height the descent rate tapers to zero at the ground
  double ground_z_m = 0.0;           ///< ground height in W
  double landed_tolerance_m = 0.1;   ///< within this of the ground and slow: landed
  /// Start in flight: armed in GUIDED (PX4: POSCTL), holding where the vehicle is at the first spin (like
  /// a SITL started airborne; SIL missions begin hovering at the scene's start pose). The
  /// companion watchdog runs from that first spin.
  bool airborne_start = false;
  double boot_clock_offset_s = 0.0;  ///< its clock (time_boot_ms, TIMESYNC) reads this much more at its start
  double clock_drift_ppm = 0.0;      ///< its clock runs this fast against the injected clock [1e-6]
  // PX4 profile only.
  double offboard_min_rate_hz = 2.0;     ///< the offboard signal: setpoints faster than this ...
  double offboard_signal_s = 1.0;        ///< ... for this long before OFFBOARD can be entered
  double offboard_loss_timeout_s = 1.0;  ///< COM_OF_LOSS_T: in OFFBOARD, no setpoint this long → POSCTL
  bool auto_offboard_request = false;    ///< a pilot's RC offboard switch: OFFBOARD requested every second
};

enum class CopterMode : std::uint32_t { kStabilize = 0, kGuided = 4, kLoiter = 5, kLand = 9, kBrake = 17 };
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
  std::uint64_t telemetry_sent = 0;     ///< LOCAL_POSITION_NED sent
  std::uint64_t interval_requests = 0;  ///< SET_MESSAGE_INTERVAL commands received
  std::uint64_t arming_refused_unhealthy = 0;
  std::uint64_t keepalives = 0;  ///< empty tunnel transfers
  std::uint64_t reboots = 0;
  std::uint64_t vehicle_commands = 0;   ///< setpoints handed to the vehicle port
  std::uint64_t offboard_refused = 0;   ///< PX4: OFFBOARD requested without the offboard signal
  std::uint64_t offboard_losses = 0;    ///< PX4: left OFFBOARD for POSCTL, setpoints stopped (COM_OF_LOSS_T)
  std::uint64_t timesync_answered = 0;  ///< TIMESYNC requests answered
};

class EmulatedAutopilot final : private TransportEvents {
 public:
  /// DroneCAN (ArduPilot's CAN serial port): `bus`, `clock` and `vehicle` outlive the autopilot.
  EmulatedAutopilot(const AutopilotConfig& config, CanBus& bus, const Clock& clock, VehiclePort& vehicle);
  /// MAVLink on a byte stream (its TELEM port over UDP or a UART): `stream` outlives it.
  EmulatedAutopilot(const AutopilotConfig& config, LinkTransport& stream, const Clock& clock,
                    VehiclePort& vehicle) noexcept;
  ~EmulatedAutopilot() override;
  EmulatedAutopilot(const EmulatedAutopilot&) = delete;
  EmulatedAutopilot& operator=(const EmulatedAutopilot&) = delete;

  /// One autopilot cycle: receive, run the mode logic, command the vehicle, report.
  void spinOnce() noexcept;
  /// The pilot's mode switch (RC): takes effect at once, as a DO_SET_MODE would.
  void pilotSetMode(CopterMode m) noexcept { setMode(m); }
  /// Fault injection: the autopilot restarts now (uptime 0, every stream off, the
  /// companion's requests forgotten). `in_flight`: a watchdog reset, armed state and mode
  /// kept (holding where it is); otherwise disarmed in STABILIZE.
  void reboot(bool in_flight) noexcept;
  /// The interval a stream was set to (zero: off).
  [[nodiscard]] Duration streamInterval(std::uint32_t msgid) const noexcept;

  [[nodiscard]] CopterMode mode() const noexcept { return mode_; }
  /// The mode as HEARTBEAT reports it (ArduPilot: the Copter mode; PX4: main/sub mode).
  [[nodiscard]] std::uint32_t customMode() const noexcept;
  /// PX4: the offboard signal is there now (OFFBOARD may be entered).
  [[nodiscard]] bool offboardSignal(TimePoint now) const noexcept;
  [[nodiscard]] bool armed() const noexcept { return armed_; }
  [[nodiscard]] Failsafe failsafe() const noexcept { return failsafe_; }
  /// When the current failsafe began (valid while failsafe() != kNone).
  [[nodiscard]] TimePoint failsafeSince() const noexcept { return failsafe_since_; }
  [[nodiscard]] bool companionIdentified() const noexcept { return companion_identified_; }
  [[nodiscard]] const AutopilotStats& stats() const noexcept { return stats_; }
  /// DroneCAN only (the CanBus constructor).
  [[nodiscard]] const dronecan::DroneCanNode& node() const noexcept { return *node_; }
  [[nodiscard]] const mavlink::ParserStats& parserStats() const noexcept { return parser_.stats(); }

 private:
  struct StreamSlot {
    std::uint32_t msgid = 0;
    Duration interval{};  ///< zero: off
    TimePoint next{};
  };
  static constexpr std::size_t kStreamSlots = 4;

  struct Target {
    Setpoint sp;
    bool use_position = false;
    bool use_velocity = false;
    bool use_yaw = false;
    bool timed_out = false;
  };
  void onMavlinkBytes(const std::uint8_t* bytes, std::size_t size, TimePoint stamp) noexcept override;
  void pollCan(TimePoint now) noexcept;
  void initStreams() noexcept;
  [[nodiscard]] bool px4() const noexcept { return config_.profile == AutopilotProfile::kPx4; }
  [[nodiscard]] std::uint8_t setModePx4(const mavlink::CommandLong& c, TimePoint now) noexcept;
  void px4Offboard(TimePoint now) noexcept;
  void handleMavlink(const mavlink::Frame& f, TimePoint now) noexcept;
  void handleCommand(const mavlink::CommandLong& c, TimePoint now) noexcept;
  void handleSetpoint(const mavlink::SetPositionTargetLocalNed& m, TimePoint now) noexcept;
  void control(TimePoint now) noexcept;
  void report(TimePoint now) noexcept;
  void sendStreams(TimePoint now) noexcept;
  [[nodiscard]] Duration defaultInterval(std::uint32_t msgid) const noexcept;
  [[nodiscard]] std::uint8_t setInterval(std::uint32_t msgid, float interval_us, TimePoint now) noexcept;
  void enterFailsafe(TimePoint now) noexcept;
  void setMode(CopterMode m) noexcept;
  void text(std::uint8_t severity, const char* message) noexcept;
  void ack(const mavlink::CommandLong& c, std::uint8_t result) noexcept;
  template <typename M>
  void send(const M& m) noexcept;
  [[nodiscard]] std::uint32_t bootMs(TimePoint now) const noexcept;
  /// Its own clock (time since boot, ns) at injected time `now`.
  [[nodiscard]] std::int64_t bootNs(TimePoint now) const noexcept;
  [[nodiscard]] Setpoint holdHere(const VehicleState& s) const noexcept;
  [[nodiscard]] bool onGround(const VehicleState& s) const noexcept;

  AutopilotConfig config_;
  const Clock& clock_;
  VehiclePort& vehicle_;
  std::unique_ptr<dronecan::DroneCanNode> node_;  // DroneCAN; null on a byte stream
  LinkTransport* stream_ = nullptr;               // the byte stream; null on DroneCAN
  mavlink::Sender tx_;
  mavlink::Parser parser_;
  bool started_ = false;
  TimePoint start_{};
  std::array<StreamSlot, kStreamSlots> streams_{};
  TimePoint last_tunnel_tx_{};
  std::uint8_t companion_health_ = 0;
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
  bool px4_signal_ = false;  // PX4: setpoints arriving without a break longer than 1/offboard_min_rate_hz
  TimePoint px4_signal_since_{};
  TimePoint px4_last_setpoint_{};
  TimePoint next_offboard_request_{};
  AutopilotStats stats_{};
};

}  // namespace snbv::sim
