#include "snbv/firmware_bridge/autopilot_link.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "snbv/firmware_bridge/dronecan_transport.hpp"
#include "snbv/firmware_bridge/ned.hpp"
#include "snbv/firmware_bridge/px4_mode.hpp"

namespace snbv {
namespace {

Duration periodOf(double rate_hz) noexcept {
  return fromSeconds(1.0 / std::max(rate_hz, 1e-3));
}

bool finite(const Eigen::Vector3d& v) noexcept {
  return v.allFinite();
}

double yawOf(const Eigen::Quaterniond& q_W_B) noexcept {
  const Eigen::Matrix3d R = q_W_B.toRotationMatrix();
  return std::atan2(R(1, 0), R(0, 0));
}

// A hold where the vehicle is: its position, zero velocity, its yaw.
Setpoint holdAt(const VehicleState& s, TimePoint now) noexcept {
  Setpoint hold;
  hold.stamp = now;
  hold.p_W = s.p_W_B;
  hold.yaw_rad = yawOf(s.q_W_B);
  return hold;
}

// Advances a periodic deadline; after a stall it restarts from now rather than bursting.
void advance(TimePoint& next, TimePoint now, Duration period) noexcept {
  next += period;
  if (next <= now) next = now + period;
}

constexpr std::uint8_t kMavTypeOnboardController = 18;
constexpr std::uint8_t kMavAutopilotInvalid = 8;

}  // namespace

const char* toString(LinkState s) noexcept {
  switch (s) {
    case LinkState::kDown: return "down";
    case LinkState::kUp: return "up";
    case LinkState::kHolding: return "holding";
    case LinkState::kStandby: return "standby";
  }
  return "?";
}

AutopilotLink::AutopilotLink(const LinkConfig& config, CanBus& bus, const Clock& clock)
    : AutopilotLink(config, std::make_unique<DroneCanTransport>(config, bus), clock) {}

AutopilotLink::AutopilotLink(const LinkConfig& config, std::unique_ptr<DroneCanTransport> owned,
                             const Clock& clock)
    : AutopilotLink(config, static_cast<LinkTransport&>(*owned), clock) {
  owned_transport_ = std::move(owned);
}

AutopilotLink::~AutopilotLink() = default;

AutopilotLink::AutopilotLink(const LinkConfig& config, LinkTransport& transport, const Clock& clock) noexcept
    : config_(config),
      clock_(clock),
      transport_(transport),
      mav_tx_(static_cast<std::uint8_t>(config.mavlink_sysid),
              static_cast<std::uint8_t>(config.mavlink_compid)),
      timeout_(fromSeconds(config.autopilot_timeout_s)),
      heartbeat_timeout_(fromSeconds(config.heartbeat_timeout_s)),
      retry_(fromSeconds(config.command_retry_s)),
      statustext_interval_(fromSeconds(config.statustext_min_interval_s)),
      setpoint_period_(periodOf(config.setpoint_rate_hz)),
      heartbeat_period_(periodOf(config.heartbeat_rate_hz)) {
  timesync_period_ = config.timesync_rate_hz > 0.0 ? periodOf(config.timesync_rate_hz) : Duration::zero();
  // Attitude first: each position report then finds a fresh attitude (the state is built
  // when the position arrives).
  streams_[0] = {mavlink::AttitudeQuaternion::kId, config.stream_rate_hz, true};
  streams_[1] = {mavlink::LocalPositionNed::kId, config.stream_rate_hz, true};
  // ArduPilot's HEARTBEAT is 1 Hz by default; faster, a mode change is seen sooner.
  streams_[2] = {mavlink::Heartbeat::kId, config.heartbeat_request_hz, false};
  if (config.heartbeat_request_hz <= 0.0) streams_[2].acked = true;  // leave it at 1 Hz
}

std::uint32_t AutopilotLink::bootMs(TimePoint now) const noexcept {
  return static_cast<std::uint32_t>(
      std::chrono::duration_cast<std::chrono::milliseconds>(now - start_).count());
}

void AutopilotLink::spinOnce() noexcept {
  const TimePoint now = clock_.now();
  if (!started_) {
    started_ = true;
    start_ = now;
    next_setpoint_ = next_heartbeat_ = next_request_ = next_timesync_ = now;
  }
  transport_.poll(*this, now);
  stats_.transport_rejected = transport_.stats().rx_rejected;
  updateState(now);
  requestStreams(now);
  sendDue(now);
  sendStatusTextDue(now);
}

void AutopilotLink::onPeerUptime(std::uint32_t uptime_s) noexcept {
  if (uptime_known_ && uptime_s < last_uptime_s_) autopilotRebooted();
  uptime_known_ = true;
  last_uptime_s_ = uptime_s;
}

void AutopilotLink::onMavlinkBytes(const std::uint8_t* bytes, std::size_t size, TimePoint stamp) noexcept {
  parser_.push(bytes, size);
  const TimePoint now = clock_.now();
  mavlink::Frame f;
  while (parser_.poll(f)) handleMavlink(f, std::min(stamp, now));
}

void AutopilotLink::autopilotRebooted() noexcept {
  ++stats_.autopilot_reboots;
  for (Stream& s : streams_) {
    s.acked = s.rate_hz <= 0.0;
    s.heard = false;
  }
  pending_stream_ = -1;
  boot_ms_known_ = false;
  timesync_.reset();  // its clock restarted: the old offset is wrong
  statusText(mavlink::kSevWarning, "snbv: autopilot rebooted, requesting streams");
}

void AutopilotLink::streamReceived(std::uint32_t msgid, std::uint32_t time_boot_ms, TimePoint now) noexcept {
  // A clock going back by more than a second is a reboot (small steps back are reordering);
  // so is one that jumps further ahead than our own clock went (+1 s). Both in modulo-2^32
  // arithmetic: time_boot_ms wraps every 49.7 days, and 0xFFFFFFF0 → 0x10 is 32 ms forward.
  if (boot_ms_known_) {
    const std::uint32_t back_ms = last_boot_ms_ - time_boot_ms;
    const std::uint32_t ahead_ms = time_boot_ms - last_boot_ms_;
    const double elapsed_ms = toSeconds(now - last_boot_rx_) * 1000.0;
    if (back_ms > 1000u && static_cast<double>(ahead_ms) > elapsed_ms + 1000.0) autopilotRebooted();
  }
  boot_ms_known_ = true;
  last_boot_ms_ = time_boot_ms;
  last_boot_rx_ = now;
  for (Stream& s : streams_) {
    if (s.msgid != msgid) continue;
    s.last_rx = now;
    s.heard = true;
  }
}

void AutopilotLink::handleAck(const mavlink::CommandAck& ack, TimePoint now) noexcept {
  if (ack.command != mavlink::kCmdSetMessageInterval || pending_stream_ < 0) return;
  // ArduPilot's ACK names the command, not the message: one request is outstanding at a time.
  Stream& s = streams_[static_cast<std::size_t>(pending_stream_)];
  pending_stream_ = -1;
  if (ack.result == mavlink::kResultAccepted) {
    ++stats_.stream_requests_acked;
    s.acked = true;
    s.acked_at = now;
    next_request_ = now;
  } else {
    ++stats_.stream_requests_refused;
    if (!s.required) s.acked = true;  // not essential: keep what the autopilot gives
    next_request_ = now + retry_;
  }
}

void AutopilotLink::requestStreams(TimePoint now) noexcept {
  if (!heartbeatFresh(now)) return;  // nobody to ask yet (its HEARTBEAT comes unasked)
  for (Stream& s : streams_) {
    if (!s.required) continue;  // HEARTBEAT has its own supervision
    const TimePoint since = s.heard ? std::max(s.last_rx, s.acked_at) : s.acked_at;
    if (s.acked && now - since >= timeout_) {
      ++stats_.streams_stopped;  // the autopilot stopped it (a reboot, a GCS changing rates)
      s.acked = false;
      s.heard = false;
    }
  }
  if (pending_stream_ >= 0) {
    if (now - pending_since_ < retry_) return;
    ++stats_.stream_requests_unanswered;
    pending_stream_ = -1;
  }
  if (now < next_request_) return;
  for (std::size_t i = 0; i < kStreams; ++i) {
    if (streams_[i].acked) continue;
    mavlink::CommandLong c;
    c.command = mavlink::kCmdSetMessageInterval;
    c.param[0] = static_cast<float>(streams_[i].msgid);
    c.param[1] = static_cast<float>(std::round(1e6 / std::max(streams_[i].rate_hz, 1e-3)));
    c.target_system = static_cast<std::uint8_t>(config_.autopilot_sysid);
    c.target_component = static_cast<std::uint8_t>(config_.autopilot_compid);
    if (!sendMavlink(c).isOk()) return;
    ++stats_.stream_requests_sent;
    pending_stream_ = static_cast<int>(i);
    pending_since_ = now;
    return;
  }
}

bool AutopilotLink::streamsAcked() const noexcept {
  for (const Stream& s : streams_) {
    if (!s.acked) return false;
  }
  return true;
}

bool AutopilotLink::heartbeatFresh(TimePoint now) const noexcept {
  return heartbeat_heard_ && now - last_heartbeat_ < heartbeat_timeout_;
}

bool AutopilotLink::streamsFresh(TimePoint now) const noexcept {
  for (const Stream& s : streams_) {
    if (s.required && (!s.heard || now - s.last_rx >= timeout_)) return false;
  }
  return true;
}

bool AutopilotLink::autopilotInControlMode() const noexcept {
  if (!autopilot_.armed) return false;
  if (config_.autopilot == AutopilotKind::kPx4)
    return px4::mainMode(autopilot_.custom_mode) == px4::kMainOffboard;
  return autopilot_.custom_mode == static_cast<std::uint32_t>(config_.guided_mode);
}

void AutopilotLink::handleMavlink(const mavlink::Frame& f, TimePoint now) noexcept {
  if (f.header.sysid != config_.autopilot_sysid || f.header.compid != config_.autopilot_compid) {
    ++stats_.mavlink_foreign;
    return;
  }
  autopilot_.heard = true;
  switch (f.header.msgid) {
    case mavlink::Heartbeat::kId: {
      mavlink::Heartbeat hb;
      (void)unpack(f, hb);
      ++stats_.autopilot_heartbeats;
      heartbeat_heard_ = true;
      last_heartbeat_ = now;
      autopilot_.armed = (hb.base_mode & mavlink::kModeFlagSafetyArmed) != 0;
      autopilot_.custom_mode = hb.custom_mode;
      autopilot_.system_status = hb.system_status;
      break;
    }
    case mavlink::LocalPositionNed::kId: {
      (void)unpack(f, last_pos_);
      streamReceived(f.header.msgid, last_pos_.time_boot_ms, now);
      if (TimePoint t{}; pose_sink_ != nullptr && autopilotTime(last_pos_.time_boot_ms, now, t)) {
        pose_sink_->onPosition(t, ned::toEnu(Eigen::Vector3d(last_pos_.x, last_pos_.y, last_pos_.z)));
      }
      if (!att_heard_) break;  // no state without an attitude (never a made-up yaw)
      const VehicleState s = ned::fromMavlink(last_pos_, last_att_);
      if (!finite(s.p_W_B) || !finite(s.v_W)) break;  // never act on a broken state
      vehicle_ = s;
      vehicle_.stamp = now;
      vehicle_.armed = autopilot_.armed;
      has_vehicle_ = true;
      ++stats_.state_updates;
      if (state_ == LinkState::kStandby || state_ == LinkState::kDown) {
        // PX4's proof of life before OFFBOARD: hold where the vehicle is (frozen once in control).
        keepalive_ = holdAt(vehicle_, now);
        has_keepalive_ = true;
      }
      if (need_hold_) {
        hold_ = holdAt(vehicle_, now);
        has_hold_ = true;
        need_hold_ = false;
      }
      break;
    }
    case mavlink::AttitudeQuaternion::kId: {
      (void)unpack(f, last_att_);
      streamReceived(f.header.msgid, last_att_.time_boot_ms, now);
      att_heard_ = true;
      if (TimePoint t{}; pose_sink_ != nullptr && autopilotTime(last_att_.time_boot_ms, now, t)) {
        pose_sink_->onAttitude(t, ned::attitudeToEnu(Eigen::Quaterniond(last_att_.q1, last_att_.q2,
                                                                        last_att_.q3, last_att_.q4)));
      }
      if (has_vehicle_) {
        const VehicleState s = ned::fromMavlink(last_pos_, last_att_);
        if (s.q_W_B.coeffs().allFinite()) {
          vehicle_.q_W_B = s.q_W_B;
          vehicle_.omega_B = s.omega_B;
        }
      }
      break;
    }
    case mavlink::CommandAck::kId: {
      mavlink::CommandAck ack;
      (void)unpack(f, ack);
      ++stats_.acks;
      std::size_t slot = ack.command % kAckSlots;
      for (std::size_t i = 0; i < kAckSlots; ++i) {
        if (ack_used_[i] && acks_[i].command == ack.command) slot = i;
      }
      acks_[slot] = ack;
      ack_used_[slot] = true;
      handleAck(ack, now);
      break;
    }
    case mavlink::Timesync::kId: {
      mavlink::Timesync ts;
      (void)unpack(f, ts);
      handleTimesync(ts, now);
      break;
    }
    case mavlink::StatusText::kId:
      (void)unpack(f, autopilot_.last_text);
      ++stats_.status_texts;
      break;
    default: break;
  }
}

void AutopilotLink::handleTimesync(const mavlink::Timesync& m, TimePoint now) noexcept {
  if (m.tc1 != 0) {
    (void)timesync_.onAnswer(m.tc1, m.ts1, now);  // refusals are counted by the estimator
    return;
  }
  // A request of the autopilot's (ArduPilot sends them too): answered as it answers ours.
  mavlink::Timesync answer;
  answer.tc1 = std::max<std::int64_t>(1, now.time_since_epoch().count());
  answer.ts1 = m.ts1;
  answer.target_system = static_cast<std::uint8_t>(config_.autopilot_sysid);
  answer.target_component = static_cast<std::uint8_t>(config_.autopilot_compid);
  if (sendMavlink(answer).isOk()) ++stats_.timesync_requests_answered;
}

bool AutopilotLink::autopilotTime(std::uint32_t time_boot_ms, TimePoint now, TimePoint& out) noexcept {
  if (!timesync_.synced()) {
    ++stats_.pose_samples_unsynced;
    return false;
  }
  out = timesync_.bootMsToCompanion(time_boot_ms, now);
  return true;
}

void AutopilotLink::setState(LinkState s) noexcept {
  if (s == state_) return;
  state_ = s;
  if (listener_ != nullptr) listener_->onLinkState(s);
}

void AutopilotLink::enterState(LinkState s, TimePoint now) noexcept {
  (void)now;
  const LinkState from = state_;
  if (s == from) return;
  switch (s) {
    case LinkState::kDown:
      ++stats_.link_losses;
      statusText(mavlink::kSevWarning, "snbv: autopilot link lost");
      break;
    case LinkState::kStandby:
      if (from == LinkState::kUp || from == LinkState::kHolding) {
        ++stats_.control_losses;
        statusText(mavlink::kSevNotice, config_.autopilot == AutopilotKind::kPx4
                                            ? "snbv: not armed in OFFBOARD, paused"
                                            : "snbv: not armed in GUIDED, paused");
      }
      break;
    case LinkState::kHolding:
      ++stats_.recoveries;
      statusText(mavlink::kSevNotice, config_.autopilot == AutopilotKind::kPx4
                                          ? "snbv: in OFFBOARD, holding, replanning"
                                          : "snbv: in GUIDED, holding, replanning");
      break;
    case LinkState::kUp:
      if (!ever_up_) statusText(mavlink::kSevInfo, "snbv: companion in control");
      ever_up_ = true;
      break;
  }
  if (s != LinkState::kUp) {
    has_goal_ = false;  // the old goal is stale; the planner must send a new one
  }
  if (s == LinkState::kHolding) {
    has_hold_ = false;
    need_hold_ = true;  // hold where the next reported position says we are
  } else if (s != LinkState::kUp) {
    has_hold_ = false;
    need_hold_ = false;
  }
  setState(s);
}

void AutopilotLink::updateState(TimePoint now) noexcept {
  const bool contact = heartbeatFresh(now) && streamsFresh(now);
  const bool control = contact && autopilotInControlMode();
  if (!contact) {
    enterState(LinkState::kDown, now);
  } else if (!control) {
    enterState(LinkState::kStandby, now);
  } else if (state_ == LinkState::kDown || state_ == LinkState::kStandby) {
    enterState(ever_up_ ? LinkState::kHolding : LinkState::kUp, now);
  }
}

void AutopilotLink::resumeAfterRecovery() noexcept {
  if (state_ != LinkState::kHolding) return;
  goal_ = hold_;
  has_goal_ = has_hold_;
  need_hold_ = false;
  setState(LinkState::kUp);
}

Status AutopilotLink::holdNow() noexcept {
  ++stats_.failure_holds;
  if ((state_ != LinkState::kUp && state_ != LinkState::kHolding) || !has_vehicle_) {
    has_goal_ = false;
    return {StatusCode::kUnavailable, "not in control: nothing to hold"};
  }
  const TimePoint now = clock_.now();
  const Setpoint hold = holdAt(vehicle_, now);
  if (state_ == LinkState::kHolding) {
    hold_ = hold;
    has_hold_ = true;
    need_hold_ = false;
  } else {
    goal_ = hold;
    has_goal_ = true;
  }
  next_setpoint_ = now;  // out at once, not at the stream's next slot
  stream_idle_ = true;
  sendDue(now);
  return Status::ok();
}

void AutopilotLink::statusText(std::uint8_t severity, const char* text) noexcept {
  if (text_count_ == kTextQueue) {
    ++stats_.statustexts_dropped;
    return;
  }
  mavlink::StatusText& m = texts_[(text_head_ + text_count_) % kTextQueue];
  m = mavlink::StatusText{};
  m.severity = severity;
  const std::size_t n = std::min(std::strlen(text), m.text.size());
  std::memcpy(m.text.data(), text, n);
  ++text_count_;
}

void AutopilotLink::sendStatusTextDue(TimePoint now) noexcept {
  if (text_count_ == 0 || !started_) return;
  if (text_sent_ && now - last_text_ < statustext_interval_) return;
  if (!sendMavlink(texts_[text_head_]).isOk()) return;
  text_head_ = (text_head_ + 1) % kTextQueue;
  --text_count_;
  text_sent_ = true;
  last_text_ = now;
  ++stats_.statustexts_sent;
}

void AutopilotLink::clearSetpoint() noexcept {
  has_goal_ = false;
  // PX4 keeps getting a stream (or leaves OFFBOARD): a hold where the vehicle is now, never
  // the one from before control began.
  if (has_vehicle_) {
    keepalive_ = holdAt(vehicle_, clock_.now());
    has_keepalive_ = true;
  }
}

Status AutopilotLink::setSetpoint(const Setpoint& sp) noexcept {
  if (!finite(sp.p_W) || !finite(sp.v_W) || !std::isfinite(sp.yaw_rad) || !std::isfinite(sp.yaw_rate_radps)) {
    ++stats_.setpoints_refused;
    return {StatusCode::kInvalidArgument, "non-finite setpoint"};
  }
  if (!goalsAllowed()) {
    ++stats_.setpoints_refused;
    return {StatusCode::kUnavailable, "autopilot link not up: no new goals"};
  }
  goal_ = sp;
  has_goal_ = true;
  return Status::ok();
}

template <typename M>
Status AutopilotLink::sendMavlink(const M& m) noexcept {
  std::uint8_t buf[mavlink::kMaxFrame];
  const std::size_t n = mav_tx_.write(m, buf, sizeof buf);
  const Status s = transport_.sendFrame(buf, n);
  if (!s.isOk()) ++stats_.send_failures;
  return s;
}

void AutopilotLink::sendSetpoint(const Setpoint& sp, TimePoint now) noexcept {
  auto m = ned::toMavlink(sp, static_cast<std::uint8_t>(config_.autopilot_sysid),
                          static_cast<std::uint8_t>(config_.autopilot_compid));
  m.time_boot_ms = bootMs(now);
  if (!sendMavlink(m).isOk()) return;
  if (sent_any_setpoint_) {
    const double dt = toSeconds(now - last_setpoint_sent_);
    if (stats_.setpoints_sent + stats_.hold_setpoints_sent == 1 || dt < stats_.setpoint_interval_min_s) {
      stats_.setpoint_interval_min_s = dt;
    }
    stats_.setpoint_interval_max_s = std::max(stats_.setpoint_interval_max_s, dt);
  }
  sent_any_setpoint_ = true;
  last_setpoint_sent_ = now;
}

void AutopilotLink::sendDue(TimePoint now) noexcept {
  LocalReport report;
  report.uptime_s =
      static_cast<std::uint32_t>(std::chrono::duration_cast<std::chrono::seconds>(now - start_).count());
  report.health = service_health_;  // our own health only, never the link's (see the header)
  report.link_state = static_cast<std::uint16_t>(state_);
  transport_.report(report, now);
  if (now >= next_heartbeat_) {
    mavlink::Heartbeat hb;
    hb.type = kMavTypeOnboardController;
    hb.autopilot = kMavAutopilotInvalid;
    hb.system_status = state_ == LinkState::kUp ? mavlink::kStateActive : mavlink::kStateStandby;
    (void)sendMavlink(hb);
    advance(next_heartbeat_, now, heartbeat_period_);
  }
  if (timesync_period_ > Duration::zero() && heartbeat_heard_ && now >= next_timesync_) {
    mavlink::Timesync req;
    req.ts1 = timesync_.request(now);
    req.target_system = static_cast<std::uint8_t>(config_.autopilot_sysid);
    req.target_component = static_cast<std::uint8_t>(config_.autopilot_compid);
    (void)sendMavlink(req);
    advance(next_timesync_, now, timesync_period_);
  }
  if (now >= next_setpoint_) {
    const Setpoint* sp = nullptr;
    if (state_ == LinkState::kUp && has_goal_) sp = &goal_;
    if (state_ == LinkState::kHolding && has_hold_) sp = &hold_;
    // PX4 leaves OFFBOARD (and refuses to enter it) without a setpoint stream above 2 Hz.
    if (sp == nullptr && config_.autopilot == AutopilotKind::kPx4 && state_ != LinkState::kDown &&
        has_keepalive_) {
      sp = &keepalive_;
    }
    if (sp == nullptr) {
      next_setpoint_ = now;  // the first setpoint goes out as soon as there is one
      stream_idle_ = true;
      return;
    }
    if (stream_idle_) next_setpoint_ = now;  // the stream's phase starts at its first setpoint
    stream_idle_ = false;
    sendSetpoint(*sp, now);
    if (sp == &hold_) {
      ++stats_.hold_setpoints_sent;
    } else if (sp == &keepalive_) {
      ++stats_.keepalive_setpoints_sent;
    } else {
      ++stats_.setpoints_sent;
    }
    advance(next_setpoint_, now, setpoint_period_);
  }
}

Status AutopilotLink::sendCommand(std::uint16_t command, const std::array<float, 7>& params) noexcept {
  if (!heartbeatFresh(clock_.now())) return {StatusCode::kUnavailable, "autopilot not heard"};
  mavlink::CommandLong c;
  c.param = params;
  c.command = command;
  c.target_system = static_cast<std::uint8_t>(config_.autopilot_sysid);
  c.target_component = static_cast<std::uint8_t>(config_.autopilot_compid);
  return sendMavlink(c);
}

Status AutopilotLink::arm(bool on) noexcept {
  return sendCommand(mavlink::kCmdComponentArmDisarm, {on ? 1.0f : 0.0f, 0, 0, 0, 0, 0, 0});
}
Status AutopilotLink::setGuidedMode() noexcept {
  if (config_.autopilot == AutopilotKind::kPx4) {
    return sendCommand(mavlink::kCmdDoSetMode, {static_cast<float>(mavlink::kModeFlagCustomModeEnabled),
                                                static_cast<float>(px4::kMainOffboard), 0, 0, 0, 0, 0});
  }
  return sendCommand(mavlink::kCmdDoSetMode, {static_cast<float>(mavlink::kModeFlagCustomModeEnabled),
                                              static_cast<float>(config_.guided_mode), 0, 0, 0, 0, 0});
}
Status AutopilotLink::takeoff(double altitude_m) noexcept {
  if (!std::isfinite(altitude_m) || altitude_m <= 0.0)
    return {StatusCode::kInvalidArgument, "bad takeoff altitude"};
  return sendCommand(mavlink::kCmdNavTakeoff, {0, 0, 0, 0, 0, 0, static_cast<float>(altitude_m)});
}
Status AutopilotLink::land() noexcept {
  return sendCommand(mavlink::kCmdNavLand, {0, 0, 0, 0, 0, 0, 0});
}

bool AutopilotLink::lastAck(std::uint16_t command, mavlink::CommandAck& out) const noexcept {
  for (std::size_t i = 0; i < kAckSlots; ++i) {
    if (ack_used_[i] && acks_[i].command == command) {
      out = acks_[i];
      return true;
    }
  }
  return false;
}

bool AutopilotLink::vehicleState(VehicleState& out) const noexcept {
  if (!has_vehicle_) return false;
  out = vehicle_;
  return true;
}

}  // namespace snbv
