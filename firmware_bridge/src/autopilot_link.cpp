#include "snbv/firmware_bridge/autopilot_link.hpp"


#include <algorithm>
#include <cmath>

#include "snbv/firmware_bridge/mavlink_tunnel.hpp"
#include "snbv/firmware_bridge/ned.hpp"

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

// Advances a periodic deadline; after a stall it restarts from now rather than bursting.
void advance(TimePoint& next, TimePoint now, Duration period) noexcept {
  next += period;
  if (next <= now) next = now + period;
}

constexpr std::uint32_t kArduCopterGuided = 4;
constexpr std::uint8_t kMavTypeOnboardController = 18;
constexpr std::uint8_t kMavAutopilotInvalid = 8;

}  // namespace

const char* toString(LinkState s) noexcept {
  switch (s) {
    case LinkState::kDown: return "down";
    case LinkState::kUp: return "up";
    case LinkState::kHolding: return "holding";
  }
  return "?";
}

AutopilotLink::AutopilotLink(const LinkConfig& config, CanBus& bus, const Clock& clock) noexcept
    : config_(config),
      clock_(clock),
      node_(bus, static_cast<std::uint8_t>(config.node_id)),
      mav_tx_(static_cast<std::uint8_t>(config.mavlink_sysid),
              static_cast<std::uint8_t>(config.mavlink_compid)),
      timeout_(fromSeconds(config.autopilot_timeout_s)),
      setpoint_period_(periodOf(config.setpoint_rate_hz)),
      node_status_period_(periodOf(config.node_status_rate_hz)),
      heartbeat_period_(periodOf(config.heartbeat_rate_hz)) {
  node_.setNodeInfo(nodeInfo("org.snbv.companion", 0, 1));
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
    next_setpoint_ = next_node_status_ = next_heartbeat_ = now;
  }
  dronecan::Transfer t;
  while (node_.poll(t)) handleTransfer(t, now);
  updateState(now);
  sendDue(now);
}

void AutopilotLink::handleTransfer(const dronecan::Transfer& t, TimePoint now) noexcept {
  if (t.meta.source != config_.autopilot_node_id) return;
  heard_ = true;
  last_heard_ = std::min(t.stamp, now);
  if (t.meta.kind != dronecan::TransferKind::kMessage) return;
  switch (t.meta.type_id) {
    case dronecan::NodeStatus::kTypeId: {
      dronecan::NodeStatus ns;
      if (decode(t.payload, t.size, ns)) autopilot_.node_health = ns.health;
      break;
    }
    case dronecan::ArmingStatus::kTypeId: {
      dronecan::ArmingStatus as;
      if (decode(t.payload, t.size, as)) autopilot_.armed = as.status == dronecan::ArmingStatus::kFullyArmed;
      break;
    }
    case dronecan::Targetted::kTypeId: {
      dronecan::Targetted tunnel;
      if (!node_.tunnelFor(t, tunnel)) break;
      parser_.push(tunnel.buffer.data(), tunnel.buffer_len);
      mavlink::Frame f;
      while (parser_.poll(f)) handleMavlink(f, now);
      break;
    }
    default: break;
  }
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
      autopilot_.armed = (hb.base_mode & mavlink::kModeFlagSafetyArmed) != 0;
      autopilot_.custom_mode = hb.custom_mode;
      autopilot_.system_status = hb.system_status;
      break;
    }
    case mavlink::LocalPositionNed::kId: {
      (void)unpack(f, last_pos_);
      const VehicleState s = ned::fromMavlink(last_pos_, last_att_);
      if (!finite(s.p_W_B) || !finite(s.v_W)) break;  // never act on a broken state
      vehicle_ = s;
      vehicle_.stamp = now;
      vehicle_.armed = autopilot_.armed;
      has_vehicle_ = true;
      ++stats_.state_updates;
      if (need_hold_) {
        hold_ = Setpoint{};
        hold_.stamp = now;
        hold_.p_W = vehicle_.p_W_B;
        hold_.yaw_rad = yawOf(vehicle_.q_W_B);
        has_hold_ = true;
        need_hold_ = false;
      }
      break;
    }
    case mavlink::AttitudeQuaternion::kId: {
      (void)unpack(f, last_att_);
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
      break;
    }
    case mavlink::StatusText::kId:
      (void)unpack(f, autopilot_.last_text);
      ++stats_.status_texts;
      break;
    default: break;
  }
}

void AutopilotLink::setState(LinkState s) noexcept {
  if (s == state_) return;
  state_ = s;
  if (listener_ != nullptr) listener_->onLinkState(s);
}

void AutopilotLink::updateState(TimePoint now) noexcept {
  const bool alive = heard_ && now - last_heard_ < timeout_;
  if (state_ != LinkState::kDown && !alive) {
    ++stats_.link_losses;
    has_goal_ = false;  // the old goal is stale; the planner must send a new one
    has_hold_ = false;
    need_hold_ = false;
    setState(LinkState::kDown);
  } else if (state_ == LinkState::kDown && alive) {
    if (ever_up_) {
      ++stats_.recoveries;
      has_hold_ = false;
      need_hold_ = true;  // hold where the next reported position says we are
      setState(LinkState::kHolding);
    } else {
      ever_up_ = true;
      setState(LinkState::kUp);
    }
  }
}

void AutopilotLink::resumeAfterRecovery() noexcept {
  if (state_ != LinkState::kHolding) return;
  goal_ = hold_;
  has_goal_ = has_hold_;
  need_hold_ = false;
  setState(LinkState::kUp);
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
  const Status s = sendMavlinkTunnel(node_, mav_tx_, static_cast<std::uint8_t>(config_.autopilot_node_id),
                                     static_cast<std::int8_t>(config_.serial_id), m);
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
  if (now >= next_node_status_) {
    dronecan::NodeStatus ns;
    ns.uptime_sec =
        static_cast<std::uint32_t>(std::chrono::duration_cast<std::chrono::seconds>(now - start_).count());
    ns.health = std::max<std::uint8_t>(service_health_ & 3u, state_ == LinkState::kDown
                                                                 ? dronecan::NodeStatus::kWarning
                                                                 : dronecan::NodeStatus::kOk);
    ns.mode = dronecan::NodeStatus::kOperational;
    ns.vendor_specific_status_code = static_cast<std::uint16_t>(state_);
    if (!node_.sendNodeStatus(ns).isOk()) ++stats_.send_failures;
    advance(next_node_status_, now, node_status_period_);
  }
  if (now >= next_heartbeat_) {
    mavlink::Heartbeat hb;
    hb.type = kMavTypeOnboardController;
    hb.autopilot = kMavAutopilotInvalid;
    hb.system_status = state_ == LinkState::kUp ? mavlink::kStateActive : mavlink::kStateStandby;
    (void)sendMavlink(hb);
    advance(next_heartbeat_, now, heartbeat_period_);
  }
  if (now >= next_setpoint_) {
    const Setpoint* sp = nullptr;
    if (state_ == LinkState::kUp && has_goal_) sp = &goal_;
    if (state_ == LinkState::kHolding && has_hold_) sp = &hold_;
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
    } else {
      ++stats_.setpoints_sent;
    }
    advance(next_setpoint_, now, setpoint_period_);
  }
}

Status AutopilotLink::sendCommand(std::uint16_t command, const std::array<float, 7>& params) noexcept {
  if (state_ == LinkState::kDown) return {StatusCode::kUnavailable, "autopilot link down"};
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
  return sendCommand(mavlink::kCmdDoSetMode, {static_cast<float>(mavlink::kModeFlagCustomModeEnabled),
                                              static_cast<float>(kArduCopterGuided), 0, 0, 0, 0, 0});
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
