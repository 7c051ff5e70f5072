#pragma once
/// DroneCanNode: one DroneCAN node on a CanBus — transfer-id bookkeeping, sending
/// messages, service calls and MAVLink bytes through uavcan.tunnel.Targetted, receiving
/// through the Reassembler, and answering GetNodeInfo by itself. Both ends of the link
/// (the companion's AutopilotLink and the SIL's emulated autopilot) are built on it, so
/// they speak the very same frames. Single-threaded, allocation-free after construction.

#include <cstddef>
#include <cstdint>

#include "snbv/firmware_bridge/can_bus.hpp"
#include "snbv/firmware_bridge/dronecan.hpp"
#include "snbv/firmware_bridge/dronecan_types.hpp"

namespace snbv::dronecan {

/// Priorities used on the link (0 highest). The tunnel carries the setpoints.
inline constexpr std::uint8_t kPriorityTunnel = 24;
inline constexpr std::uint8_t kPriorityNodeStatus = 20;
inline constexpr std::uint8_t kPriorityService = 30;
inline constexpr std::uint8_t kPriorityArming = 20;

/// How this node fills the tunnel fields it sends (everything but the bytes and target).
struct TunnelTx {
  std::uint8_t protocol = Targetted::kProtocolMavlink2;
  std::uint8_t options = 0;
  std::uint32_t baudrate = 0;  ///< 24 bits
};

/// Which received tunnel transfers are for this node.
struct TunnelMatch {
  std::int8_t serial_id = 0;  ///< only this serial_id is accepted (int5)
  /// ArduPilot accepts a transfer by serial_id and source node alone, whatever its
  /// target_node (AP_DroneCAN_serial.cpp handle_tunnel_targetted): false models that.
  bool require_target = true;
};

struct NodeStats {
  std::uint64_t transfers_sent = 0;
  std::uint64_t send_failures = 0;  ///< a frame the bus refused (ring full)
  std::uint64_t node_info_answered = 0;
  std::uint64_t tunnel_rx = 0;            ///< tunnel transfers for us
  std::uint64_t tunnel_other = 0;         ///< tunnel transfers for another node
  std::uint64_t tunnel_wrong_serial = 0;  ///< tunnel transfers for us on another serial_id (dropped)
  std::uint64_t decode_errors = 0;        ///< complete transfers whose payload did not decode
};

class DroneCanNode {
 public:
  /// `bus` outlives the node. Installs kernel/user-space filters for the link's types.
  DroneCanNode(CanBus& bus, std::uint8_t node_id,
               Duration session_timeout = std::chrono::seconds(2)) noexcept;

  [[nodiscard]] std::uint8_t nodeId() const noexcept { return node_id_; }
  /// The identity GetNodeInfo answers with (its status part is refreshed from the last
  /// NodeStatus sent).
  void setNodeInfo(const GetNodeInfoResponse& info) noexcept { info_ = info; }

  [[nodiscard]] Status sendMessage(std::uint16_t type_id, std::uint64_t signature,
                                   const std::uint8_t* payload, std::size_t size,
                                   std::uint8_t priority) noexcept;
  [[nodiscard]] Status sendNodeStatus(const NodeStatus& status) noexcept;
  [[nodiscard]] Status sendArmingStatus(const ArmingStatus& status) noexcept;
  /// GetNodeInfo request to `destination`.
  [[nodiscard]] Status requestNodeInfo(std::uint8_t destination) noexcept;
  /// MAVLink bytes to `target_node`, in Targetted transfers of at most 120 bytes each, with
  /// the protocol/options/baudrate of setTunnelTx(). `size` 0 sends one empty transfer (a
  /// keep-alive, as ArduPilot sends every 500 ms). kInvalidArgument for a serial_id outside int5.
  [[nodiscard]] Status sendTunnel(std::uint8_t target_node, std::int8_t serial_id, const std::uint8_t* bytes,
                                  std::size_t size) noexcept;
  void setTunnelTx(const TunnelTx& tx) noexcept { tunnel_tx_ = tx; }

  /// Drains the bus until one transfer for the caller is complete (GetNodeInfo requests
  /// are answered here and not returned). `out.payload` is valid until the next poll().
  [[nodiscard]] bool poll(Transfer& out) noexcept;

  /// True when `t` is a tunnel transfer for this node under `match` (any protocol value:
  /// the bytes are a stream whatever the sender calls it); fills `out`. Counted either way.
  [[nodiscard]] bool tunnelFor(const Transfer& t, Targetted& out, const TunnelMatch& match) noexcept;

  [[nodiscard]] const RxStats& rxStats() const noexcept { return rx_.stats(); }
  [[nodiscard]] const NodeStats& stats() const noexcept { return stats_; }

 private:
  [[nodiscard]] Status sendTransfer(const TransferMeta& meta, std::uint64_t signature,
                                    const std::uint8_t* payload, std::size_t size) noexcept;

  CanBus& bus_;
  std::uint8_t node_id_;
  Reassembler rx_;
  TransferIdCounter tids_;
  GetNodeInfoResponse info_{};
  TunnelTx tunnel_tx_{};
  NodeStats stats_{};
};

}  // namespace snbv::dronecan
