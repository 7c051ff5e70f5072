#include "snbv/sim_autopilot/emulated_autopilot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>

#include "snbv/firmware_bridge/mavlink_tunnel.hpp"
#include "snbv/firmware_bridge/ned.hpp"
#include "snbv/firmware_bridge/px4_mode.hpp"

namespace snbv::sim {
namespace {

constexpr std::uint8_t kMavTypeQuadrotor = 2;
constexpr std::uint8_t kMavAutopilotArdupilot = 3;
constexpr float kForceDisarmMagic = 21196.0f;

Duration periodOf(double hz) noexcept {
  return fromSeconds(1.0 / std::max(hz, 1e-3));
}

void advance(TimePoint& next, TimePoint now, Duration period) noexcept {
  next += period;
  if (next <= now) next = now + period;
}

double yawOf(const Eigen::Quaterniond& q) noexcept {
  const Eigen::Matrix3d R = q.toRotationMatrix();
  return std::atan2(R(1, 0), R(0, 0));
}

bool finiteTarget(const mavlink::SetPositionTargetLocalNed& m) noexcept {
  const float v[] = {m.x, m.y, m.z, m.vx, m.vy, m.vz, m.afx, m.afy, m.afz, m.yaw, m.yaw_rate};
  for (std::size_t i = 0; i < 11; ++i) {
    const bool ignored = (i < 9 && (m.type_mask & (mavlink::kIgnorePx << i)) != 0) ||
                         (i == 9 && (m.type_mask & mavlink::kIgnoreYaw) != 0) ||
                         (i == 10 && (m.type_mask & mavlink::kIgnoreYawRate) != 0);
    if (!ignored && !std::isfinite(v[i])) return false;
  }
  return true;
}

// A COMMAND_LONG float parameter as a non-negative whole number; NaN, negative or huge
// values (never a valid mode or message id) map to UINT32_MAX instead of an undefined cast.
std::uint32_t wholeParam(float v) noexcept {
  if (!std::isfinite(v) || v < 0.0f || v > 16777215.0f) return UINT32_MAX;
  return static_cast<std::uint32_t>(v);
}

}  // namespace

EmulatedAutopilot::EmulatedAutopilot(const AutopilotConfig& config, LinkTransport& stream, const Clock& clock,
                                     VehiclePort& vehicle) noexcept
    : config_(config),
      clock_(clock),
      vehicle_(vehicle),
      stream_(&stream),
      tx_(static_cast<std::uint8_t>(config.sysid), static_cast<std::uint8_t>(config.compid)) {
  initStreams();
}

void EmulatedAutopilot::initStreams() noexcept {
  streams_[0].msgid = mavlink::LocalPositionNed::kId;
  streams_[1].msgid = mavlink::AttitudeQuaternion::kId;
  streams_[2].msgid = mavlink::SysStatus::kId;
  streams_[3].msgid = mavlink::Heartbeat::kId;
  for (StreamSlot& slot : streams_) slot.interval = defaultInterval(slot.msgid);
}

EmulatedAutopilot::EmulatedAutopilot(const AutopilotConfig& config, CanBus& bus, const Clock& clock,
                                     VehiclePort& vehicle)
    : config_(config),
      clock_(clock),
      vehicle_(vehicle),
      node_(std::make_unique<dronecan::DroneCanNode>(bus, static_cast<std::uint8_t>(config.node_id))),
      tx_(static_cast<std::uint8_t>(config.sysid), static_cast<std::uint8_t>(config.compid)) {
  initStreams();
  node_->setNodeInfo(nodeInfo("org.snbv.sim.autopilot", 4, 5));
  // AP_DroneCAN_serial.cpp update(): protocol UNDEFINED, LOCK_PORT, the port's baud.
  dronecan::TunnelTx tx;
  tx.protocol = dronecan::Targetted::kProtocolUndefined;
  tx.options = dronecan::Targetted::kOptionLockPort;
  tx.baudrate = std::min<std::uint32_t>(config.baudrate, 0xFFFFFFu);
  node_->setTunnelTx(tx);
}

EmulatedAutopilot::~EmulatedAutopilot() = default;

// ArduPilot: Copter's SRn_* are 0 on this port: only HEARTBEAT, one of GCS_MAVLINK's
// deferred messages, has a default (1 Hz); SET_MESSAGE_INTERVAL can change that one too.
// PX4: its mavlink module's onboard mode (mavlink_main.cpp MAVLINK_MODE_ONBOARD) streams
// LOCAL_POSITION_NED at 30 Hz, ATTITUDE_QUATERNION at 50 Hz, SYS_STATUS at 1 Hz; HEARTBEAT 1 Hz.
Duration EmulatedAutopilot::defaultInterval(std::uint32_t msgid) const noexcept {
  if (msgid == mavlink::Heartbeat::kId) return periodOf(config_.status_rate_hz);
  if (!px4()) return Duration::zero();
  switch (msgid) {
    case mavlink::LocalPositionNed::kId: return periodOf(30.0);
    case mavlink::AttitudeQuaternion::kId: return periodOf(50.0);
    case mavlink::SysStatus::kId: return periodOf(1.0);
    default: return Duration::zero();
  }
}

std::uint32_t EmulatedAutopilot::customMode() const noexcept {
  if (!px4()) return static_cast<std::uint32_t>(mode_);
  switch (mode_) {
    case CopterMode::kGuided: return px4::customMode(px4::kMainOffboard);
    case CopterMode::kLoiter: return px4::customMode(px4::kMainPosctl);
    case CopterMode::kBrake: return px4::customMode(px4::kMainAuto, px4::kSubAutoLoiter);
    case CopterMode::kLand: return px4::customMode(px4::kMainAuto, px4::kSubAutoLand);
    case CopterMode::kStabilize:
    default: return px4::customMode(px4::kMainManual);
  }
}

bool EmulatedAutopilot::offboardSignal(TimePoint now) const noexcept {
  const Duration max_gap = periodOf(config_.offboard_min_rate_hz);
  return px4_signal_ && now - px4_last_setpoint_ <= max_gap &&
         now - px4_signal_since_ >= fromSeconds(config_.offboard_signal_s);
}

// DO_SET_MODE as PX4's commander takes it: param1 base mode with CUSTOM_MODE_ENABLED, param2
// the main mode, param3 the sub mode. A transition it refuses is TEMPORARILY_REJECTED.
std::uint8_t EmulatedAutopilot::setModePx4(const mavlink::CommandLong& c, TimePoint now) noexcept {
  const std::uint32_t main = wholeParam(c.param[1]);
  const std::uint32_t sub = wholeParam(c.param[2]);
  CopterMode m;
  if (main == px4::kMainOffboard) {
    m = CopterMode::kGuided;
  } else if (main == px4::kMainPosctl) {
    m = CopterMode::kLoiter;
  } else if (main == px4::kMainManual) {
    m = CopterMode::kStabilize;
  } else if (main == px4::kMainAuto && sub == px4::kSubAutoLoiter) {
    m = CopterMode::kBrake;
  } else if (main == px4::kMainAuto && sub == px4::kSubAutoLand) {
    m = CopterMode::kLand;
  } else {
    return mavlink::kResultUnsupported;
  }
  if (m == CopterMode::kGuided && !offboardSignal(now)) {
    ++stats_.offboard_refused;
    text(mavlink::kSevCritical, "Switching to Offboard is currently not available");
    return mavlink::kResultTemporarilyRejected;
  }
  setMode(m);
  return mavlink::kResultAccepted;
}

// In OFFBOARD the setpoint stream is the proof of life: COM_OF_LOSS_T without one and PX4
// fails safe (COM_OBL_RC_ACT 0: Position mode, holding where it is).
void EmulatedAutopilot::px4Offboard(TimePoint now) noexcept {
  if (mode_ == CopterMode::kGuided &&
      now - px4_last_setpoint_ > fromSeconds(config_.offboard_loss_timeout_s)) {
    ++stats_.offboard_losses;
    ++stats_.failsafes;
    setMode(CopterMode::kLoiter);
    text(mavlink::kSevCritical, "Failsafe: offboard signal lost, position mode");
  }
  if (config_.auto_offboard_request && armed_ && mode_ != CopterMode::kGuided && mode_ != CopterMode::kLand &&
      now >= next_offboard_request_) {
    next_offboard_request_ = now + std::chrono::seconds(1);
    if (offboardSignal(now)) setMode(CopterMode::kGuided);
  }
}

Duration EmulatedAutopilot::streamInterval(std::uint32_t msgid) const noexcept {
  for (const StreamSlot& s : streams_) {
    if (s.msgid == msgid) return s.interval;
  }
  return Duration::zero();
}

// GCS_Common.cpp set_message_interval(): 0 resets to the default (SRn_* = 0 on this port:
// off), -1 stops, below 1 ms is 1 ms; a message it cannot stream is FAILED.
std::uint8_t EmulatedAutopilot::setInterval(std::uint32_t msgid, float interval_us, TimePoint now) noexcept {
  for (StreamSlot& s : streams_) {
    if (s.msgid != msgid) continue;
    if (interval_us == 0.0f) {
      s.interval = defaultInterval(msgid);
    } else if (!std::isfinite(interval_us) || interval_us < 0.0f) {
      s.interval = Duration::zero();
    } else {
      const double ms = std::clamp(std::floor(static_cast<double>(interval_us) / 1000.0), 1.0, 60000.0);
      s.interval = std::chrono::milliseconds(static_cast<std::int64_t>(ms));
    }
    s.next = now;
    return mavlink::kResultAccepted;
  }
  return mavlink::kResultFailed;
}

void EmulatedAutopilot::reboot(bool in_flight) noexcept {
  ++stats_.reboots;
  const TimePoint now = clock_.now();
  start_ = now;
  for (StreamSlot& s : streams_) {
    s.interval = defaultInterval(s.msgid);
    s.next = now;
  }
  next_status_ = now;
  parser_ = mavlink::Parser{};
  has_target_ = false;
  streaming_ = false;
  companion_hb_seen_ = false;
  px4_signal_ = false;
  node_info_requested_ = false;
  companion_identified_ = false;
  failsafe_ = Failsafe::kNone;
  hold_ = holdHere(vehicle_.state());
  if (!in_flight) {
    armed_ = !vehicle_.setArmed(false);
    mode_ = CopterMode::kStabilize;
  }
}

std::int64_t EmulatedAutopilot::bootNs(TimePoint now) const noexcept {
  const double since_start_ns = static_cast<double>((now - start_).count());
  const double ns =
      since_start_ns * (1.0 + config_.clock_drift_ppm * 1e-6) + config_.boot_clock_offset_s * 1e9;
  return ns > 0.0 ? static_cast<std::int64_t>(ns) : 0;
}

std::uint32_t EmulatedAutopilot::bootMs(TimePoint now) const noexcept {
  return static_cast<std::uint32_t>(bootNs(now) / 1000000);
}

template <typename M>
void EmulatedAutopilot::send(const M& m) noexcept {
  if (node_) {
    (void)sendMavlinkTunnel(*node_, tx_, static_cast<std::uint8_t>(config_.companion_node_id),
                            static_cast<std::int8_t>(config_.serial_id), m);
  } else {
    std::uint8_t buf[mavlink::kMaxFrame];
    const std::size_t n = tx_.write(m, buf, sizeof buf);
    (void)stream_->sendFrame(buf, n);
  }
  last_tunnel_tx_ = clock_.now();
}

void EmulatedAutopilot::text(std::uint8_t severity, const char* message) noexcept {
  mavlink::StatusText st;
  st.severity = severity;
  // NUL-padded, not necessarily NUL-terminated (MAVLink STATUSTEXT).
  const std::size_t n = std::min(std::strlen(message), st.text.size());
  std::memcpy(st.text.data(), message, n);
  send(st);
}

void EmulatedAutopilot::ack(const mavlink::CommandLong& c, std::uint8_t result) noexcept {
  mavlink::CommandAck a;
  a.command = c.command;
  a.result = result;
  a.target_system = static_cast<std::uint8_t>(config_.companion_sysid);
  a.target_component = static_cast<std::uint8_t>(config_.companion_compid);
  if (result != mavlink::kResultAccepted) ++stats_.commands_denied;
  send(a);
}

Setpoint EmulatedAutopilot::holdHere(const VehicleState& s) const noexcept {
  Setpoint sp;
  sp.stamp = clock_.now();
  sp.p_W = s.p_W_B;
  sp.yaw_rad = yawOf(s.q_W_B);
  return sp;
}

bool EmulatedAutopilot::onGround(const VehicleState& s) const noexcept {
  return s.p_W_B.z() <= config_.ground_z_m + config_.landed_tolerance_m && std::abs(s.v_W.z()) < 0.2;
}

void EmulatedAutopilot::setMode(CopterMode m) noexcept {
  if (m == mode_) return;
  mode_ = m;
  const VehicleState s = vehicle_.state();
  if (m == CopterMode::kBrake || m == CopterMode::kLoiter) hold_ = holdHere(s);
  if (m == CopterMode::kGuided) {
    failsafe_ = Failsafe::kNone;  // the companion took control back
    has_target_ = false;
    hold_ = holdHere(s);
    streaming_ = false;
    next_offboard_request_ = clock_.now();
  }
  if (m == CopterMode::kLand) {
    hold_ = holdHere(s);
  }
}

void EmulatedAutopilot::spinOnce() noexcept {
  const TimePoint now = clock_.now();
  if (!started_) {
    started_ = true;
    start_ = now;
    next_status_ = next_reject_text_ = last_tunnel_tx_ = now;
    if (config_.airborne_start && vehicle_.setArmed(true)) {
      // ArduPilot starts in GUIDED; PX4 in POSCTL (OFFBOARD needs the companion's stream first).
      setMode(px4() ? CopterMode::kLoiter : CopterMode::kGuided);
      armed_ = true;
      armed_at_ = now;
      hold_ = holdHere(vehicle_.state());
    }
  }
  if (node_) {
    pollCan(now);
  } else {
    stream_->poll(*this, now);
  }
  control(now);
  report(now);
}

void EmulatedAutopilot::onMavlinkBytes(const std::uint8_t* bytes, std::size_t size,
                                       TimePoint stamp) noexcept {
  (void)stamp;
  parser_.push(bytes, size);
  const TimePoint now = clock_.now();
  mavlink::Frame f;
  while (parser_.poll(f)) handleMavlink(f, now);
}

void EmulatedAutopilot::pollCan(TimePoint now) noexcept {
  dronecan::Transfer t;
  while (node_->poll(t)) {
    if (t.meta.source != config_.companion_node_id) continue;
    if (t.meta.kind == dronecan::TransferKind::kResponse &&
        t.meta.type_id == dronecan::GetNodeInfoResponse::kTypeId) {
      dronecan::GetNodeInfoResponse info;
      companion_identified_ = decode(t.payload, t.size, info);
      continue;
    }
    if (t.meta.kind != dronecan::TransferKind::kMessage) continue;
    if (t.meta.type_id == dronecan::NodeStatus::kTypeId) {
      dronecan::NodeStatus ns;
      if (decode(t.payload, t.size, ns)) companion_health_ = ns.health;
      companion_seen_ = true;
      if (!node_info_requested_) node_info_requested_ = node_->requestNodeInfo(t.meta.source).isOk();
      continue;
    }
    // handle_tunnel_targetted(): serial_id and source node decide, not protocol or target.
    dronecan::Targetted tunnel;
    dronecan::TunnelMatch match;
    match.serial_id = static_cast<std::int8_t>(config_.serial_id);
    match.require_target = false;
    if (!node_->tunnelFor(t, tunnel, match)) continue;
    onMavlinkBytes(tunnel.buffer.data(), tunnel.buffer_len, now);
  }
}

void EmulatedAutopilot::handleMavlink(const mavlink::Frame& f, TimePoint now) noexcept {
  if (f.header.sysid != config_.companion_sysid || f.header.compid != config_.companion_compid) {
    ++stats_.mavlink_foreign;
    return;
  }
  // Any valid message from the companion proves it alive (its heartbeat, setpoints, commands).
  companion_hb_seen_ = true;
  last_companion_hb_ = now;
  switch (f.header.msgid) {
    case mavlink::Heartbeat::kId: ++stats_.companion_heartbeats; break;
    case mavlink::CommandLong::kId: {
      mavlink::CommandLong c;
      (void)unpack(f, c);
      if (c.target_system == config_.sysid &&
          (c.target_component == config_.compid || c.target_component == 0)) {
        handleCommand(c, now);
      }
      break;
    }
    case mavlink::SetPositionTargetLocalNed::kId: {
      mavlink::SetPositionTargetLocalNed m;
      (void)unpack(f, m);
      handleSetpoint(m, now);
      break;
    }
    case mavlink::Timesync::kId: {
      // GCS_Common.cpp handle_timesync: answers carry tc1 != 0 and are ignored; a request is
      // answered at once with the time since boot in ns (micros64() * 1000), ts1 echoed.
      mavlink::Timesync m;
      (void)unpack(f, m);
      if (m.tc1 != 0) break;
      mavlink::Timesync answer;
      answer.tc1 = bootNs(now) / 1000 * 1000;  // microsecond resolution, as micros64()
      answer.ts1 = m.ts1;
      answer.target_system = static_cast<std::uint8_t>(config_.companion_sysid);
      answer.target_component = static_cast<std::uint8_t>(config_.companion_compid);
      send(answer);
      ++stats_.timesync_answered;
      break;
    }
    default: break;
  }
}

void EmulatedAutopilot::handleCommand(const mavlink::CommandLong& c, TimePoint now) noexcept {
  ++stats_.commands;
  const VehicleState s = vehicle_.state();
  switch (c.command) {
    case mavlink::kCmdDoSetMode: {
      if (px4()) {
        ack(c, setModePx4(c, now));
        return;
      }
      const std::uint32_t m = wholeParam(c.param[1]);
      if (m != 0 && m != 4 && m != 5 && m != 9 && m != 17) {
        ack(c, mavlink::kResultUnsupported);
        return;
      }
      setMode(static_cast<CopterMode>(m));
      ack(c, mavlink::kResultAccepted);
      return;
    }
    case mavlink::kCmdSetMessageInterval:
      ++stats_.interval_requests;
      ack(c, setInterval(wholeParam(c.param[0]), c.param[1], now));
      return;
    case mavlink::kCmdComponentArmDisarm:
      if (c.param[0] >= 0.5f) {
        if (armed_) {
          ack(c, mavlink::kResultAccepted);
        } else if (companion_seen_ && companion_health_ != dronecan::NodeStatus::kOk) {
          ++stats_.arming_refused_unhealthy;
          char msg[50];
          std::snprintf(msg, sizeof msg, "PreArm: Node %d unhealthy!", config_.companion_node_id);
          text(mavlink::kSevCritical, msg);
          ack(c, mavlink::kResultFailed);
        } else if ((px4() ? mode_ == CopterMode::kLand : mode_ != CopterMode::kGuided) ||
                   !vehicle_.setArmed(true)) {
          ack(c, mavlink::kResultDenied);
        } else {
          armed_ = true;
          armed_at_ = now;
          failsafe_ = Failsafe::kNone;
          streaming_ = false;
          has_target_ = false;
          hold_ = holdHere(s);
          text(mavlink::kSevInfo, "Arming motors");
          ack(c, mavlink::kResultAccepted);
        }
      } else {
        if (!armed_) {
          ack(c, mavlink::kResultAccepted);
        } else if (!onGround(s) && c.param[1] != kForceDisarmMagic) {
          ack(c, mavlink::kResultDenied);
        } else {
          armed_ = !vehicle_.setArmed(false);
          ack(c, armed_ ? mavlink::kResultFailed : mavlink::kResultAccepted);
        }
      }
      return;
    case mavlink::kCmdNavTakeoff: {
      if (px4()) {  // PX4 switches to AUTO_TAKEOFF: not modelled
        ack(c, mavlink::kResultUnsupported);
        return;
      }
      if (!armed_ || mode_ != CopterMode::kGuided || !onGround(s) || !std::isfinite(c.param[6]) ||
          c.param[6] <= 0) {
        ack(c, mavlink::kResultTemporarilyRejected);
        return;
      }
      target_ = Target{};
      target_.sp = holdHere(s);
      target_.sp.p_W.z() = config_.ground_z_m + static_cast<double>(c.param[6]);
      target_.use_position = true;
      target_.use_yaw = true;
      has_target_ = true;
      ack(c, mavlink::kResultAccepted);
      return;
    }
    case mavlink::kCmdNavLand:
      setMode(CopterMode::kLand);
      ack(c, mavlink::kResultAccepted);
      return;
    default: ack(c, mavlink::kResultUnsupported); return;
  }
}

void EmulatedAutopilot::handleSetpoint(const mavlink::SetPositionTargetLocalNed& m, TimePoint now) noexcept {
  if (m.target_system != config_.sysid || (m.target_component != config_.compid && m.target_component != 0) ||
      m.coordinate_frame != mavlink::kFrameLocalNed || !finiteTarget(m)) {
    ++stats_.setpoints_invalid;
    return;
  }
  if (px4()) {
    // mavlink_receiver: any valid setpoint for us is the offboard signal, in every mode; a
    // break longer than 1/offboard_min_rate_hz starts it over.
    if (!px4_signal_ || now - px4_last_setpoint_ > periodOf(config_.offboard_min_rate_hz))
      px4_signal_since_ = now;
    px4_signal_ = true;
    px4_last_setpoint_ = now;
  }
  if (!armed_) {
    ++stats_.setpoints_rejected_disarmed;
    if (now >= next_reject_text_) {
      text(mavlink::kSevWarning, "Setpoint rejected: disarmed");
      next_reject_text_ = now + std::chrono::seconds(1);
    }
    return;
  }
  if (mode_ != CopterMode::kGuided) {
    ++stats_.setpoints_rejected_mode;
    return;
  }
  const VehicleState s = vehicle_.state();
  Target t;
  t.sp = ned::fromMavlink(m);
  t.sp.stamp = now;
  t.use_position = (m.type_mask & mavlink::kIgnorePosition) == 0;
  t.use_velocity = (m.type_mask & mavlink::kIgnoreVelocity) == 0;
  t.use_yaw = (m.type_mask & mavlink::kIgnoreYaw) == 0;
  if (!t.use_position) t.sp.p_W = s.p_W_B;  // velocity control: track from where we are
  if (!t.use_yaw) t.sp.yaw_rad = yawOf(s.q_W_B);
  target_ = t;
  has_target_ = true;
  streaming_ = true;
  last_setpoint_ = now;
  ++stats_.setpoints_accepted;
}

void EmulatedAutopilot::enterFailsafe(TimePoint now) noexcept {
  ++stats_.failsafes;
  setMode(CopterMode::kBrake);
  failsafe_ = Failsafe::kHold;
  failsafe_since_ = now;
  text(mavlink::kSevCritical, "Failsafe: companion lost, holding");
}

void EmulatedAutopilot::control(TimePoint now) noexcept {
  if (!armed_) return;
  if (px4()) px4Offboard(now);
  const VehicleState s = vehicle_.state();
  const Duration companion_timeout = fromSeconds(config_.companion_timeout_s);
  if (config_.companion_failsafe && mode_ == CopterMode::kGuided && failsafe_ == Failsafe::kNone) {
    const TimePoint hb_ref = companion_hb_seen_ ? std::max(last_companion_hb_, armed_at_) : armed_at_;
    const bool hb_lost = now - hb_ref >= companion_timeout;
    const bool sp_lost = config_.setpoint_failsafe && streaming_ && now - last_setpoint_ >= companion_timeout;
    if (hb_lost || sp_lost) enterFailsafe(now);
  }
  if (failsafe_ == Failsafe::kHold && now - failsafe_since_ >= fromSeconds(config_.failsafe_hold_s)) {
    setMode(CopterMode::kLand);
    failsafe_ = Failsafe::kLand;
    text(mavlink::kSevCritical, "Failsafe: landing");
  }

  Setpoint cmd = hold_;
  switch (mode_) {
    case CopterMode::kGuided:
      if (has_target_) {
        if (streaming_ && !target_.timed_out && target_.use_velocity &&
            now - last_setpoint_ >= fromSeconds(config_.guided_timeout_s)) {
          // GUID_TIMEOUT: an old velocity target no longer drives the vehicle.
          target_.timed_out = true;
          target_.sp.v_W.setZero();
          target_.sp.a_W.setZero();
          target_.sp.yaw_rate_radps = 0.0;
          if (!target_.use_position) target_.sp.p_W = s.p_W_B;
          ++stats_.velocity_timeouts;
        }
        cmd = target_.sp;
        if (target_.use_velocity && !target_.use_position && !target_.timed_out) cmd.p_W = s.p_W_B;
      }
      break;
    case CopterMode::kLand: {
      // Velocity-controlled descent like ArduPilot's LAND: the vertical target follows the
      // vehicle and the feed-forward sets the rate, tapered in the last land_flare_m so a
      // vehicle without ground contact touches down instead of sinking through it.
      cmd = hold_;
      const double height_m = std::max(0.0, s.p_W_B.z() - config_.ground_z_m);
      const double taper = config_.land_flare_m > 0.0 ? std::min(1.0, height_m / config_.land_flare_m) : 1.0;
      cmd.p_W.z() = config_.ground_z_m + height_m;
      cmd.v_W = Eigen::Vector3d(0, 0, -config_.land_speed_mps * taper);
      if (onGround(s)) {
        armed_ = !vehicle_.setArmed(false);
        if (!armed_) text(mavlink::kSevInfo, "Landed: disarmed");
        return;
      }
      break;
    }
    case CopterMode::kBrake:
    case CopterMode::kLoiter:
    case CopterMode::kStabilize:
    default: cmd = hold_; break;
  }
  cmd.stamp = now;
  vehicle_.command(cmd);
  ++stats_.vehicle_commands;
}

void EmulatedAutopilot::report(TimePoint now) noexcept {
  sendStreams(now);
  if (now >= next_status_) {
    dronecan::NodeStatus ns;
    ns.uptime_sec =
        static_cast<std::uint32_t>(std::chrono::duration_cast<std::chrono::seconds>(now - start_).count());
    ns.health = failsafe_ != Failsafe::kNone ? dronecan::NodeStatus::kWarning : dronecan::NodeStatus::kOk;
    if (node_) (void)node_->sendNodeStatus(ns);
    dronecan::ArmingStatus as;
    as.status = armed_ ? dronecan::ArmingStatus::kFullyArmed : dronecan::ArmingStatus::kDisarmed;
    if (node_) (void)node_->sendArmingStatus(as);
    advance(next_status_, now, periodOf(config_.status_rate_hz));
  }
}

void EmulatedAutopilot::sendStreams(TimePoint now) noexcept {
  const VehicleState s = vehicle_.state();
  for (StreamSlot& slot : streams_) {
    if (slot.interval <= Duration::zero() || now < slot.next) continue;
    advance(slot.next, now, slot.interval);
    switch (slot.msgid) {
      case mavlink::LocalPositionNed::kId: {
        auto pos = ned::localPositionFromState(s);
        pos.time_boot_ms = bootMs(now);
        send(pos);
        ++stats_.telemetry_sent;
        break;
      }
      case mavlink::AttitudeQuaternion::kId: {
        auto att = ned::attitudeFromState(s);
        att.time_boot_ms = bootMs(now);
        send(att);
        break;
      }
      case mavlink::Heartbeat::kId: {
        mavlink::Heartbeat hb;
        hb.type = kMavTypeQuadrotor;
        hb.autopilot = px4() ? px4::kMavAutopilotPx4 : kMavAutopilotArdupilot;
        hb.custom_mode = customMode();
        hb.base_mode =
            static_cast<std::uint8_t>(mavlink::kModeFlagCustomModeEnabled |
                                      (mode_ == CopterMode::kGuided ? mavlink::kModeFlagGuidedEnabled : 0) |
                                      (armed_ ? mavlink::kModeFlagSafetyArmed : 0));
        hb.system_status = failsafe_ != Failsafe::kNone ? mavlink::kStateCritical
                           : armed_                     ? mavlink::kStateActive
                                                        : mavlink::kStateStandby;
        send(hb);
        break;
      }
      case mavlink::SysStatus::kId: {
        mavlink::SysStatus ss;
        ss.voltage_battery_mv = 16000;
        ss.battery_remaining = 100;
        ss.drop_rate_comm =
            static_cast<std::uint16_t>(std::min<std::uint64_t>(parser_.stats().bad_crc, 10000));
        send(ss);
        break;
      }
      default: break;
    }
  }
  // AP_DroneCAN_serial.cpp update(): a transfer at least every 500 ms, empty if need be.
  if (node_ && now - last_tunnel_tx_ > std::chrono::milliseconds(500)) {
    (void)node_->sendTunnel(static_cast<std::uint8_t>(config_.companion_node_id),
                            static_cast<std::int8_t>(config_.serial_id), nullptr, 0);
    last_tunnel_tx_ = now;
    ++stats_.keepalives;
  }
}

}  // namespace snbv::sim
