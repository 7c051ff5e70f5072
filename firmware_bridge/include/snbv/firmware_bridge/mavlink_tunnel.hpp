#pragma once
/// MAVLink 2 inside uavcan.tunnel.Targetted (CAN.md): the one place that packs a message
/// into a frame and sends it through a DroneCanNode, and that builds the GetNodeInfo answer,
/// for the companion's AutopilotLink and the SIL's emulated autopilot alike.

#include <algorithm>
#include <cstdint>
#include <cstring>

#include "snbv/common/status.hpp"
#include "snbv/firmware_bridge/dronecan_node.hpp"
#include "snbv/firmware_bridge/mavlink.hpp"

namespace snbv {

/// Packs `m` as one MAVLink 2 frame (the sender's ids, its next sequence number) and sends
/// it in Targetted transfers to `target_node` on `serial_id`. The node's status (a bus that
/// refuses the frames) is returned. Allocation-free, O(frame size); the caller's thread.
template <typename M>
[[nodiscard]] Status sendMavlinkTunnel(dronecan::DroneCanNode& node, mavlink::Sender& sender,
                                       std::uint8_t target_node, std::int8_t serial_id, const M& m) noexcept {
  std::uint8_t buf[mavlink::kMaxFrame];
  const std::size_t n = sender.write(m, buf, sizeof buf);
  return node.sendTunnel(target_node, serial_id, buf, n);
}

/// The GetNodeInfo answer of a node called `name` (truncated to the field) running software
/// `major`.`minor`.
[[nodiscard]] inline dronecan::GetNodeInfoResponse nodeInfo(const char* name, std::uint8_t major,
                                                            std::uint8_t minor) noexcept {
  dronecan::GetNodeInfoResponse info;
  info.software.major = major;
  info.software.minor = minor;
  const std::size_t n = std::min(std::strlen(name), info.name.size());
  std::copy(name, name + n, info.name.begin());
  info.name_len = static_cast<decltype(info.name_len)>(n);
  return info;
}

}  // namespace snbv
