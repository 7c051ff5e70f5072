#pragma once
/// AutopilotLink: the companion's end of the autopilot link (CAN.md "Behaviour").
///
///  - Sends our NodeStatus at `node_status_rate_hz` with a health that reflects the
///    service (setServiceHealth) and the link, answers GetNodeInfo, and sends a MAVLink
///    HEARTBEAT at `heartbeat_rate_hz` (the autopilot's companion watchdog).
///  - Tracks the autopilot: any valid transfer from `autopilot_node_id` (NodeStatus,
///    ArmingStatus, tunnel) keeps the link up; silent for `autopilot_timeout_s` → link
///    down: the listener is told, setSetpoint() refuses new goals, nothing is streamed.
///  - On recovery the link enters kHolding: it streams a hold setpoint at the first
///    position reported after recovery (zero velocity, current yaw) and refuses goals
///    until the planner calls resumeAfterRecovery().
///  - Streams the latest setpoint at `setpoint_rate_hz` as SET_POSITION_TARGET_LOCAL_NED
///    (ENU→NED through snbv::ned, the one conversion point).
///  - Decodes LOCAL_POSITION_NED + ATTITUDE_QUATERNION into a VehicleState in W,
///    HEARTBEAT (armed, mode, status), COMMAND_ACK and STATUSTEXT.
///
/// Time only from the injected Clock; one thread (the link thread) calls everything;
/// spinOnce() is allocation-free and costs O(frames received).

#include <array>
#include <cstdint>

#include "snbv/common/clock.hpp"
#include "snbv/common/status.hpp"
#include "snbv/firmware_bridge/can_bus.hpp"
#include "snbv/firmware_bridge/config.hpp"
#include "snbv/firmware_bridge/dronecan_node.hpp"
#include "snbv/firmware_bridge/mavlink.hpp"
#include "snbv/msgs/vehicle.hpp"

namespace snbv {

enum class LinkState : std::uint8_t {
  kDown,     ///< autopilot not heard within the timeout (also before the first contact)
  kUp,       ///< in contact, goals accepted
  kHolding,  ///< in contact again after a loss: holding until the planner resumes
};
[[nodiscard]] const char* toString(LinkState s) noexcept;

/// Told about every link state change, from the link thread, inside spinOnce().
class LinkListener {
 public:
  virtual ~LinkListener() = default;
  virtual void onLinkState(LinkState state) noexcept = 0;
};

struct LinkStats {
  std::uint64_t setpoints_sent = 0;
  std::uint64_t hold_setpoints_sent = 0;
  std::uint64_t setpoints_refused = 0;  ///< setSetpoint() while down or holding, or non-finite
  std::uint64_t link_losses = 0;
  std::uint64_t recoveries = 0;
  std::uint64_t autopilot_heartbeats = 0;
  std::uint64_t state_updates = 0;  ///< LOCAL_POSITION_NED received
  std::uint64_t acks = 0;
  std::uint64_t status_texts = 0;
  std::uint64_t mavlink_foreign = 0;  ///< MAVLink frames from another system/component
  std::uint64_t send_failures = 0;
  double setpoint_interval_min_s = 0.0;  ///< between consecutive streamed setpoints
  double setpoint_interval_max_s = 0.0;
};

/// What the autopilot last said about itself.
struct AutopilotStatus {
  bool heard = false;
  bool armed = false;
  std::uint32_t custom_mode = 0;   ///< ArduPilot copter mode (4 GUIDED, 9 LAND, 17 BRAKE)
  std::uint8_t system_status = 0;  ///< MAV_STATE
  std::uint8_t node_health = 0;    ///< its DroneCAN NodeStatus health
  mavlink::StatusText last_text{};
};

class AutopilotLink {
 public:
  /// `bus` and `clock` outlive the link. Nothing is sent before the first spinOnce().
  AutopilotLink(const LinkConfig& config, CanBus& bus, const Clock& clock) noexcept;

  /// One cycle: receive everything pending, update the link state, send what is due.
  /// Call at least at the setpoint rate.
  void spinOnce() noexcept;

  /// The goal to stream from now on. kUnavailable (counted) while the link is down or
  /// holding; kInvalidArgument for non-finite values.
  [[nodiscard]] Status setSetpoint(const Setpoint& sp) noexcept;
  /// Stops the setpoint stream (heartbeats go on). The autopilot then applies its own
  /// timeouts: velocity targets expire (GUID_TIMEOUT), or its setpoint-loss failsafe.
  void clearSetpoint() noexcept { has_goal_ = false; }
  /// The planner has replanned from the current state: accept goals again after a recovery.
  void resumeAfterRecovery() noexcept;
  [[nodiscard]] bool goalsAllowed() const noexcept { return state_ == LinkState::kUp; }
  [[nodiscard]] LinkState state() const noexcept { return state_; }
  void setListener(LinkListener* listener) noexcept { listener_ = listener; }
  /// The service's own health (NodeStatus health codes); the link reports at least
  /// kWarning while it is down.
  void setServiceHealth(std::uint8_t health) noexcept { service_health_ = health; }

  // COMMAND_LONG to the autopilot; the answer arrives as lastAck().
  [[nodiscard]] Status arm(bool arm) noexcept;
  [[nodiscard]] Status setGuidedMode() noexcept;
  [[nodiscard]] Status takeoff(double altitude_m) noexcept;
  [[nodiscard]] Status land() noexcept;
  /// The last COMMAND_ACK for `command`; false if none yet.
  [[nodiscard]] bool lastAck(std::uint16_t command, mavlink::CommandAck& out) const noexcept;

  /// Latest vehicle state in W (false before the first LOCAL_POSITION_NED).
  [[nodiscard]] bool vehicleState(VehicleState& out) const noexcept;
  [[nodiscard]] const AutopilotStatus& autopilot() const noexcept { return autopilot_; }
  [[nodiscard]] const LinkStats& stats() const noexcept { return stats_; }
  [[nodiscard]] const dronecan::DroneCanNode& node() const noexcept { return node_; }
  [[nodiscard]] const mavlink::ParserStats& parserStats() const noexcept { return parser_.stats(); }

 private:
  void handleTransfer(const dronecan::Transfer& t, TimePoint now) noexcept;
  void handleMavlink(const mavlink::Frame& f, TimePoint now) noexcept;
  void updateState(TimePoint now) noexcept;
  void setState(LinkState s) noexcept;
  void sendDue(TimePoint now) noexcept;
  void sendSetpoint(const Setpoint& sp, TimePoint now) noexcept;
  [[nodiscard]] Status sendCommand(std::uint16_t command, const std::array<float, 7>& params) noexcept;
  template <typename M>
  [[nodiscard]] Status sendMavlink(const M& m) noexcept;
  [[nodiscard]] std::uint32_t bootMs(TimePoint now) const noexcept;

  LinkConfig config_;
  const Clock& clock_;
  dronecan::DroneCanNode node_;
  mavlink::Sender mav_tx_;
  mavlink::Parser parser_;
  LinkListener* listener_ = nullptr;
  LinkState state_ = LinkState::kDown;
  bool ever_up_ = false;
  TimePoint start_{};
  TimePoint last_heard_{};
  bool heard_ = false;
  Duration timeout_;
  Duration setpoint_period_;
  Duration node_status_period_;
  Duration heartbeat_period_;
  TimePoint next_setpoint_{};
  TimePoint next_node_status_{};
  TimePoint next_heartbeat_{};
  TimePoint last_setpoint_sent_{};
  bool sent_any_setpoint_ = false;
  bool stream_idle_ = true;
  bool started_ = false;
  Setpoint goal_{};
  bool has_goal_ = false;
  Setpoint hold_{};
  bool has_hold_ = false;
  bool need_hold_ = false;  ///< holding, waiting for a fresh position to hold at
  VehicleState vehicle_{};
  bool has_vehicle_ = false;
  mavlink::LocalPositionNed last_pos_{};
  mavlink::AttitudeQuaternion last_att_{};
  std::uint8_t service_health_ = dronecan::NodeStatus::kOk;
  static constexpr std::size_t kAckSlots = 8;
  std::array<mavlink::CommandAck, kAckSlots> acks_{};
  std::array<bool, kAckSlots> ack_used_{};
  AutopilotStatus autopilot_{};
  LinkStats stats_{};
};

}  // namespace snbv
