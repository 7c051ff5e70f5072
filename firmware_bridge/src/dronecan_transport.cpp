#include "snbv/firmware_bridge/dronecan_transport.hpp"

#include <algorithm>

#include "snbv/firmware_bridge/mavlink_tunnel.hpp"

namespace snbv {

DroneCanTransport::DroneCanTransport(const LinkConfig& config, CanBus& bus) noexcept
    : bus_(bus),
      node_(bus, static_cast<std::uint8_t>(config.node_id)),
      autopilot_node_(static_cast<std::uint8_t>(config.autopilot_node_id)),
      serial_id_(static_cast<std::int8_t>(config.serial_id)),
      node_status_period_(fromSeconds(1.0 / std::max(config.node_status_rate_hz, 1e-3))) {
  node_.setNodeInfo(nodeInfo("org.snbv.companion", 0, 1));
}

Status DroneCanTransport::sendFrame(const std::uint8_t* frame, std::size_t size) noexcept {
  const Status s = node_.sendTunnel(autopilot_node_, serial_id_, frame, size);
  if (s.isOk()) {
    ++frames_sent_;
    bytes_sent_ += size;
  } else {
    ++frames_failed_;
  }
  return s;
}

void DroneCanTransport::poll(TransportEvents& events, TimePoint now) noexcept {
  dronecan::Transfer t;
  while (node_.poll(t)) {
    if (t.meta.source != autopilot_node_ || t.meta.kind != dronecan::TransferKind::kMessage) continue;
    switch (t.meta.type_id) {
      case dronecan::NodeStatus::kTypeId: {
        dronecan::NodeStatus ns;
        if (!decode(t.payload, t.size, ns)) break;
        events.onPeerHealth(ns.health);
        events.onPeerUptime(ns.uptime_sec);
        break;
      }
      case dronecan::ArmingStatus::kTypeId: {
        dronecan::ArmingStatus as;
        if (decode(t.payload, t.size, as))
          events.onPeerArmed(as.status == dronecan::ArmingStatus::kFullyArmed);
        break;
      }
      case dronecan::Targetted::kTypeId: {
        dronecan::Targetted tunnel;
        dronecan::TunnelMatch match;
        match.serial_id = serial_id_;
        if (!node_.tunnelFor(t, tunnel, match)) break;
        bytes_received_ += tunnel.buffer_len;
        events.onMavlinkBytes(tunnel.buffer.data(), tunnel.buffer_len, std::min(t.stamp, now));
        break;
      }
      default: break;
    }
  }
}

void DroneCanTransport::report(const LocalReport& report, TimePoint now) noexcept {
  if (!started_) {
    started_ = true;
    next_node_status_ = now;
  }
  if (now < next_node_status_) return;
  dronecan::NodeStatus ns;
  ns.uptime_sec = report.uptime_s;
  // Our own health only: ArduPilot refuses to arm while any node is not OK
  // (AP_DroneCAN_DNA_Server prearm_check), so a link not up yet must not show here.
  ns.health = static_cast<std::uint8_t>(report.health & 3u);
  ns.mode = dronecan::NodeStatus::kOperational;
  ns.vendor_specific_status_code = report.link_state;
  if (!node_.sendNodeStatus(ns).isOk()) ++frames_failed_;
  next_node_status_ += node_status_period_;
  if (next_node_status_ <= now) next_node_status_ = now + node_status_period_;
}

TransportStats DroneCanTransport::stats() const noexcept {
  const BusStats b = bus_.stats();
  const dronecan::NodeStats& n = node_.stats();
  TransportStats s;
  s.tx_frames = frames_sent_;
  s.tx_dropped = b.tx_dropped_full + b.tx_dropped_timeout + b.tx_errors;
  s.tx_bytes = bytes_sent_;
  s.rx_bytes = bytes_received_;
  s.rx_rejected = n.tunnel_wrong_serial + n.tunnel_other + n.decode_errors + b.rx_malformed;
  s.rx_errors = b.rx_errors;
  s.reconnects = b.reconnects;
  s.tx_high_water = b.tx_high_water;
  s.rx_high_water = b.rx_high_water;
  return s;
}

}  // namespace snbv
