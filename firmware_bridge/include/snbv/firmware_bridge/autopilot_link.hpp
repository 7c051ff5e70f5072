#pragma once
/// AutopilotLink: the companion's end of the autopilot link (CAN.md "Behaviour" and
/// "What ArduPilot really does"; firmware_bridge/README.md for PX4).
///
///  - Transport: a LinkTransport moves the MAVLink 2 frames (DroneCAN tunnel, UART, UDP);
///    everything below is the same on each. Over DroneCAN the transport sends on
///    `serial_id` and accepts only the autopilot node on it, whatever the protocol field.
///  - Profile (`autopilot`): ArduPilot is in control mode armed in `guided_mode` (GUIDED 4);
///    PX4 armed in OFFBOARD (HEARTBEAT custom_mode main mode 6: px4_custom_mode.h). PX4
///    enters OFFBOARD only after receiving setpoints above 2 Hz (since v1.14: for over a
///    second) and leaves it after COM_OF_LOSS_T without one (PX4 user guide, "Offboard
///    Mode"), so with PX4 the link also streams while in contact but not in control
///    (kStandby, or kUp/kHolding without a goal): a hold at the last reported position
///    (frozen once in control; re-anchored where the vehicle is by clearSetpoint()),
///    counted in keepalive_setpoints_sent. ArduPilot gets nothing outside control.
///    Facts and sources: firmware_bridge/README.md "How the link behaves with PX4".
///  - Streams: ArduPilot sends only HEARTBEAT unasked on this port. Once its HEARTBEAT is
///    heard the link requests ATTITUDE_QUATERNION and LOCAL_POSITION_NED at `stream_rate_hz`
///    with COMMAND_LONG MAV_CMD_SET_MESSAGE_INTERVAL, one request at a time, each confirmed by
///    its COMMAND_ACK, then HEARTBEAT at `heartbeat_request_hz` (the mode is read from it; a
///    refusal is accepted, its 1 Hz default stays). An un-acked or refused request is sent
///    again after `command_retry_s`; a stream silent for `autopilot_timeout_s` after its ACK
///    is requested again, and so is every stream after an autopilot reboot (its NodeStatus
///    uptime or its messages' time_boot_ms going back).
///  - Supervision: in contact = HEARTBEAT within `heartbeat_timeout_s` and every requested
///    stream within `autopilot_timeout_s`. Out of contact → kDown: the listener is told,
///    setSetpoint() refuses goals, nothing is streamed.
///  - Control: goals are streamed only while the autopilot reports itself armed in its
///    control mode (HEARTBEAT base_mode and custom_mode, above). In contact but not so →
///    kStandby (the goal is dropped, nothing streamed). Entering control again (after
///    kStandby or kDown, once the link had been up) → kHolding: a hold setpoint at the first
///    position reported after it (zero velocity, current yaw), goals refused until the
///    planner, having replanned from there, calls resumeAfterRecovery(). The very first
///    entry into control goes straight to kUp (there is no old goal).
///  - holdNow(): the onboard side failed; the goal becomes a hold at the latest position and
///    goes out at once.
///  - The transport's report (DroneCAN: NodeStatus) carries health = the service's own
///    (setServiceHealth), never lowered for the link (ArduPilot's pre-arm check refuses to
///    arm while a node is not OK); MAVLink HEARTBEAT at `heartbeat_rate_hz` on every transport.
///  - STATUSTEXT to the ground station for link events and statusText(), at most one per
///    `statustext_min_interval_s`, from a queue of 4 (a text arriving at a full queue is
///    dropped and counted).
///  - Clock: TIMESYNC requests at `timesync_rate_hz` (tc1 = 0, ts1 = our clock in ns); the
///    answers (ArduPilot: tc1 = its time since boot in ns, GCS_Common.cpp handle_timesync)
///    feed a TimeSyncEstimator (offset and drift, timeSync()). Once it is synced, every
///    LOCAL_POSITION_NED and ATTITUDE_QUATERNION goes to the PoseSampleSink stamped with its
///    time_boot_ms mapped to our clock (before that, counted in pose_samples_unsynced).
///  - Streams the latest setpoint at `setpoint_rate_hz` as SET_POSITION_TARGET_LOCAL_NED
///    (ENU→NED through snbv::ned, the one conversion point).
///
/// Time only from the injected Clock; one thread (the link thread) calls everything;
/// spinOnce() is allocation-free and costs O(frames received).

#include <array>
#include <cstdint>
#include <memory>

#include "snbv/common/clock.hpp"
#include "snbv/common/status.hpp"
#include "snbv/firmware_bridge/config.hpp"
#include "snbv/firmware_bridge/link_transport.hpp"
#include "snbv/firmware_bridge/mavlink.hpp"
#include "snbv/firmware_bridge/time_sync.hpp"
#include "snbv/msgs/vehicle.hpp"

namespace snbv {

class CanBus;
class DroneCanTransport;

enum class LinkState : std::uint8_t {
  kDown,     ///< out of contact: no HEARTBEAT or a requested stream silent (also before the first contact)
  kUp,       ///< in contact, armed in the control mode (GUIDED / OFFBOARD), goals accepted
  kHolding,  ///< in control again after a loss or a mode change: holding until the planner resumes
  kStandby,  ///< in contact but not armed in the control mode: no goals (PX4: a hold streamed)
};
[[nodiscard]] const char* toString(LinkState s) noexcept;

/// Told about every link state change, from the link thread, inside spinOnce().
class LinkListener {
 public:
  virtual ~LinkListener() = default;
  virtual void onLinkState(LinkState state) noexcept = 0;
};

/// Every pose sample of the autopilot's stream, in W and stamped in the companion's clock
/// (its time_boot_ms through the TIMESYNC estimate). From the link thread, in spinOnce().
class PoseSampleSink {
 public:
  virtual ~PoseSampleSink() = default;
  virtual void onPosition(TimePoint t, const Eigen::Vector3d& p_W_B) noexcept = 0;
  virtual void onAttitude(TimePoint t, const Eigen::Quaterniond& q_W_B) noexcept = 0;
};

struct LinkStats {
  std::uint64_t setpoints_sent = 0;
  std::uint64_t hold_setpoints_sent = 0;
  std::uint64_t keepalive_setpoints_sent =
      0;                                ///< PX4: the hold streamed while no goal (OFFBOARD proof of life)
  std::uint64_t setpoints_refused = 0;  ///< setSetpoint() while down, standby or holding, or non-finite
  std::uint64_t link_losses = 0;
  std::uint64_t recoveries = 0;  ///< entries into kHolding (after a loss or a mode change)
  std::uint64_t control_losses =
      0;  ///< the autopilot left its control mode or disarmed while we were in control
  std::uint64_t failure_holds = 0;  ///< holdNow() calls
  std::uint64_t autopilot_heartbeats = 0;
  std::uint64_t autopilot_reboots = 0;      ///< its uptime (NodeStatus) or time_boot_ms went back
  std::uint64_t stream_requests_sent = 0;   ///< SET_MESSAGE_INTERVAL commands sent (first tries and retries)
  std::uint64_t stream_requests_acked = 0;  ///< ... answered MAV_RESULT_ACCEPTED
  std::uint64_t stream_requests_refused = 0;     ///< ... answered with another result (sent again later)
  std::uint64_t stream_requests_unanswered = 0;  ///< ... without an ACK within command_retry_s (sent again)
  std::uint64_t streams_stopped = 0;             ///< an acked stream went silent: requested again
  std::uint64_t statustexts_sent = 0;
  std::uint64_t statustexts_dropped = 0;  ///< arrived at a full queue (rate limit)
  std::uint64_t transport_rejected =
      0;                            ///< mirrors the transport's rx_rejected (DroneCAN: wrong serial_id, ...)
  std::uint64_t state_updates = 0;  ///< LOCAL_POSITION_NED received
  std::uint64_t acks = 0;
  std::uint64_t status_texts = 0;
  std::uint64_t mavlink_foreign = 0;  ///< MAVLink frames from another system/component
  std::uint64_t send_failures = 0;
  std::uint64_t pose_samples_unsynced = 0;       ///< stream samples before the clock was synced (not sunk)
  std::uint64_t timesync_requests_answered = 0;  ///< TIMESYNC requests from the autopilot answered
  double setpoint_interval_min_s = 0.0;          ///< between consecutive streamed setpoints
  double setpoint_interval_max_s = 0.0;
};

/// What the autopilot last said about itself.
struct AutopilotStatus {
  bool heard = false;
  bool armed = false;
  std::uint32_t custom_mode =
      0;  ///< ArduPilot copter mode (4 GUIDED, 9 LAND, 17 BRAKE); PX4 main/sub (px4_mode.hpp)
  std::uint8_t system_status = 0;  ///< MAV_STATE
  std::uint8_t node_health = 0;    ///< its DroneCAN NodeStatus health
  mavlink::StatusText last_text{};
};

class AutopilotLink final : private TransportEvents {
 public:
  /// `transport` and `clock` outlive the link. Nothing is sent before the first spinOnce().
  AutopilotLink(const LinkConfig& config, LinkTransport& transport, const Clock& clock) noexcept;
  /// DroneCAN over `bus` (outlives the link): builds its own DroneCanTransport (allocates once).
  AutopilotLink(const LinkConfig& config, CanBus& bus, const Clock& clock);
  ~AutopilotLink() override;
  AutopilotLink(const AutopilotLink&) = delete;
  AutopilotLink& operator=(const AutopilotLink&) = delete;

  /// One cycle: receive everything pending, update the link state, send what is due.
  /// Call at least at the setpoint rate.
  void spinOnce() noexcept;

  /// The goal to stream from now on. kUnavailable (counted) unless kUp; kInvalidArgument
  /// for non-finite values.
  [[nodiscard]] Status setSetpoint(const Setpoint& sp) noexcept;
  /// Drops the goal. ArduPilot: the setpoint stream stops (heartbeats go on) and the
  /// autopilot applies its own rules (position held, velocity targets expire after
  /// GUID_TIMEOUT). PX4: a hold at the latest reported position is streamed instead, so
  /// OFFBOARD is kept.
  void clearSetpoint() noexcept;
  /// The planner has replanned from the current state: accept goals again after a recovery.
  void resumeAfterRecovery() noexcept;
  /// The onboard side failed: drop the goal and send a hold at the latest reported position
  /// now (the autopilot would hold a position target, but fly on a stale trajectory point).
  /// kUnavailable when not in control or no position was reported yet (counted either way).
  [[nodiscard]] Status holdNow() noexcept;
  /// Queues a STATUSTEXT for the ground station (truncated to 50 characters), sent at once
  /// or when the rate limit allows; dropped and counted when 4 are waiting.
  void statusText(std::uint8_t severity, const char* text) noexcept;
  /// True while the autopilot reports itself armed in its control mode (GUIDED / OFFBOARD).
  [[nodiscard]] bool autopilotInControlMode() const noexcept;
  /// True when every requested stream has been acknowledged.
  [[nodiscard]] bool streamsAcked() const noexcept;
  [[nodiscard]] bool goalsAllowed() const noexcept { return state_ == LinkState::kUp; }
  [[nodiscard]] LinkState state() const noexcept { return state_; }
  void setListener(LinkListener* listener) noexcept { listener_ = listener; }
  /// Where pose samples go (nullptr: nowhere). Set before the first spinOnce().
  void setPoseSampleSink(PoseSampleSink* sink) noexcept { pose_sink_ = sink; }
  /// The autopilot's clock on ours (link thread; stats() copies are safe to hand over).
  [[nodiscard]] const TimeSyncEstimator& timeSync() const noexcept { return timesync_; }
  /// The service's own health (NodeStatus health codes), reported as is in NodeStatus (the
  /// link's state goes in vendor_specific_status_code, not in the health).
  void setServiceHealth(std::uint8_t health) noexcept { service_health_ = health; }

  // COMMAND_LONG to the autopilot (kUnavailable until its HEARTBEAT is heard); the answer
  // arrives as lastAck().
  [[nodiscard]] Status arm(bool arm) noexcept;
  /// DO_SET_MODE to the control mode: GUIDED (`guided_mode`) or PX4 OFFBOARD (param2 6),
  /// which PX4 refuses unless our setpoint stream has been running (streamed in kStandby).
  [[nodiscard]] Status setGuidedMode() noexcept;
  [[nodiscard]] Status takeoff(double altitude_m) noexcept;
  [[nodiscard]] Status land() noexcept;
  /// The last COMMAND_ACK for `command`; false if none yet.
  [[nodiscard]] bool lastAck(std::uint16_t command, mavlink::CommandAck& out) const noexcept;

  /// Latest vehicle state in W (false before the first LOCAL_POSITION_NED that follows an
  /// ATTITUDE_QUATERNION).
  [[nodiscard]] bool vehicleState(VehicleState& out) const noexcept;
  [[nodiscard]] const AutopilotStatus& autopilot() const noexcept { return autopilot_; }
  [[nodiscard]] const LinkStats& stats() const noexcept { return stats_; }
  [[nodiscard]] const LinkTransport& transport() const noexcept { return transport_; }
  [[nodiscard]] const mavlink::ParserStats& parserStats() const noexcept { return parser_.stats(); }

 private:
  AutopilotLink(const LinkConfig& config, std::unique_ptr<DroneCanTransport> owned, const Clock& clock);
  struct Stream {
    std::uint32_t msgid = 0;
    double rate_hz = 0.0;
    bool required = true;  ///< part of contact; a refused optional one is not asked again
    bool acked = false;
    TimePoint acked_at{};
    TimePoint last_rx{};
    bool heard = false;  ///< received since the last (re)request
  };
  static constexpr std::size_t kStreams = 3;

  void onMavlinkBytes(const std::uint8_t* bytes, std::size_t size, TimePoint stamp) noexcept override;
  void onPeerUptime(std::uint32_t uptime_s) noexcept override;
  void onPeerArmed(bool armed) noexcept override { autopilot_.armed = armed; }
  void onPeerHealth(std::uint8_t health) noexcept override { autopilot_.node_health = health; }
  void handleAck(const mavlink::CommandAck& ack, TimePoint now) noexcept;
  void handleTimesync(const mavlink::Timesync& m, TimePoint now) noexcept;
  [[nodiscard]] bool autopilotTime(std::uint32_t time_boot_ms, TimePoint now, TimePoint& out) noexcept;
  void streamReceived(std::uint32_t msgid, std::uint32_t time_boot_ms, TimePoint now) noexcept;
  void autopilotRebooted() noexcept;
  void requestStreams(TimePoint now) noexcept;
  void enterState(LinkState s, TimePoint now) noexcept;
  void sendStatusTextDue(TimePoint now) noexcept;
  [[nodiscard]] bool heartbeatFresh(TimePoint now) const noexcept;
  [[nodiscard]] bool streamsFresh(TimePoint now) const noexcept;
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
  std::unique_ptr<DroneCanTransport> owned_transport_;  // only with the CanBus constructor
  LinkTransport& transport_;
  mavlink::Sender mav_tx_;
  mavlink::Parser parser_;
  LinkListener* listener_ = nullptr;
  PoseSampleSink* pose_sink_ = nullptr;
  TimeSyncEstimator timesync_;
  Duration timesync_period_{};
  TimePoint next_timesync_{};
  LinkState state_ = LinkState::kDown;
  bool ever_up_ = false;
  TimePoint start_{};
  TimePoint last_heartbeat_{};
  bool heartbeat_heard_ = false;
  Duration timeout_;
  Duration heartbeat_timeout_;
  Duration retry_;
  Duration statustext_interval_;
  std::array<Stream, kStreams> streams_{};
  int pending_stream_ = -1;  ///< index of the stream whose request awaits its ACK
  TimePoint pending_since_{};
  TimePoint next_request_{};
  bool uptime_known_ = false;
  std::uint32_t last_uptime_s_ = 0;
  std::uint32_t last_boot_ms_ = 0;
  TimePoint last_boot_rx_{};  ///< our clock when last_boot_ms_ was heard
  bool boot_ms_known_ = false;
  static constexpr std::size_t kTextQueue = 4;
  std::array<mavlink::StatusText, kTextQueue> texts_{};
  std::size_t text_head_ = 0;
  std::size_t text_count_ = 0;
  bool text_sent_ = false;
  TimePoint last_text_{};
  Duration setpoint_period_;
  Duration heartbeat_period_;
  TimePoint next_setpoint_{};
  TimePoint next_heartbeat_{};
  TimePoint last_setpoint_sent_{};
  bool sent_any_setpoint_ = false;
  bool stream_idle_ = true;
  bool started_ = false;
  Setpoint goal_{};
  bool has_goal_ = false;
  Setpoint hold_{};
  bool has_hold_ = false;
  Setpoint keepalive_{};  // PX4: hold at the last position reported outside control
  bool has_keepalive_ = false;
  bool need_hold_ = false;  ///< holding, waiting for a fresh position to hold at
  VehicleState vehicle_{};
  bool has_vehicle_ = false;
  bool att_heard_ = false;
  mavlink::LocalPositionNed last_pos_{};
  mavlink::AttitudeQuaternion last_att_{};
  std::uint8_t service_health_ = 0;  // NodeStatus OK
  static constexpr std::size_t kAckSlots = 8;
  std::array<mavlink::CommandAck, kAckSlots> acks_{};
  std::array<bool, kAckSlots> ack_used_{};
  AutopilotStatus autopilot_{};
  LinkStats stats_{};
};

}  // namespace snbv
