#include "snbv/firmware_bridge/dronecan_node.hpp"

#include <algorithm>
#include <cstring>

namespace snbv::dronecan {
namespace {
std::size_t typeCount() noexcept {
  std::size_t n = 0;
  (void)linkTypes(n);
  return n;
}
constexpr std::size_t kMaxFramesPerTransfer = 64;
}  // namespace

DroneCanNode::DroneCanNode(CanBus& bus, std::uint8_t node_id, Duration session_timeout) noexcept
    : bus_(bus),
      node_id_(node_id),
      rx_(
          node_id,
          [] {
            std::size_t n = 0;
            return linkTypes(n);
          }(),
          typeCount(), session_timeout) {
  // Only the link's traffic passes: the three message types and services addressed to us.
  constexpr std::uint32_t kMsgMask = (0xFFFFu << 8) | 0x80u | CanFilter::kEffFlag;
  const CanFilter filters[] = {
      {(std::uint32_t{NodeStatus::kTypeId} << 8) | CanFilter::kEffFlag, kMsgMask},
      {(std::uint32_t{ArmingStatus::kTypeId} << 8) | CanFilter::kEffFlag, kMsgMask},
      {(std::uint32_t{Targetted::kTypeId} << 8) | CanFilter::kEffFlag, kMsgMask},
      {(std::uint32_t{node_id} << 8) | 0x80u | CanFilter::kEffFlag,
       (0x7Fu << 8) | 0x80u | CanFilter::kEffFlag},
  };
  (void)bus_.setFilters(filters, sizeof filters / sizeof filters[0]);
}

Status DroneCanNode::sendTransfer(const TransferMeta& meta, std::uint64_t signature,
                                  const std::uint8_t* payload, std::size_t size) noexcept {
  CanFrame frames[kMaxFramesPerTransfer];
  const std::size_t n = encodeTransfer(meta, signature, payload, size, frames, kMaxFramesPerTransfer);
  if (n == 0) {
    ++stats_.send_failures;
    return {StatusCode::kInvalidArgument, "transfer cannot be encoded"};
  }
  Status result = Status::ok();
  for (std::size_t i = 0; i < n; ++i) {
    const Status s = bus_.send(frames[i]);
    if (!s.isOk()) result = s;
  }
  if (result.isOk()) {
    ++stats_.transfers_sent;
  } else {
    ++stats_.send_failures;
  }
  return result;
}

Status DroneCanNode::sendMessage(std::uint16_t type_id, std::uint64_t signature, const std::uint8_t* payload,
                                 std::size_t size, std::uint8_t priority) noexcept {
  TransferMeta m;
  m.kind = TransferKind::kMessage;
  m.priority = priority;
  m.type_id = type_id;
  m.source = node_id_;
  m.transfer_id = tids_.next(TransferKind::kMessage, type_id, 0);
  return sendTransfer(m, signature, payload, size);
}

Status DroneCanNode::sendNodeStatus(const NodeStatus& status) noexcept {
  info_.status = status;
  std::uint8_t buf[NodeStatus::kMaxSize];
  const std::size_t n = encode(status, buf, sizeof buf);
  return sendMessage(NodeStatus::kTypeId, NodeStatus::kSignature, buf, n, kPriorityNodeStatus);
}

Status DroneCanNode::sendArmingStatus(const ArmingStatus& status) noexcept {
  std::uint8_t buf[1];
  const std::size_t n = encode(status, buf, sizeof buf);
  return sendMessage(ArmingStatus::kTypeId, ArmingStatus::kSignature, buf, n, kPriorityArming);
}

Status DroneCanNode::requestNodeInfo(std::uint8_t destination) noexcept {
  TransferMeta m;
  m.kind = TransferKind::kRequest;
  m.priority = kPriorityService;
  m.type_id = GetNodeInfoResponse::kTypeId;
  m.source = node_id_;
  m.destination = destination;
  m.transfer_id = tids_.next(TransferKind::kRequest, m.type_id, destination);
  return sendTransfer(m, GetNodeInfoResponse::kSignature, nullptr, 0);
}

Status DroneCanNode::sendTunnel(std::uint8_t target_node, std::int8_t serial_id, const std::uint8_t* bytes,
                                std::size_t size) noexcept {
  if (serial_id < Targetted::kMinSerialId || serial_id > Targetted::kMaxSerialId) {
    ++stats_.send_failures;
    return {StatusCode::kInvalidArgument, "tunnel serial_id outside int5"};
  }
  Status result = Status::ok();
  std::size_t pos = 0;
  bool first = true;
  while (pos < size || (first && size == 0)) {
    first = false;
    Targetted t;
    t.protocol = tunnel_tx_.protocol;
    t.options = tunnel_tx_.options;
    t.baudrate = tunnel_tx_.baudrate;
    t.target_node = target_node;
    t.serial_id = serial_id;
    t.buffer_len = static_cast<std::uint8_t>(std::min(Targetted::kMaxBuffer, size - pos));
    if (t.buffer_len > 0) std::memcpy(t.buffer.data(), bytes + pos, t.buffer_len);
    pos += t.buffer_len;
    std::uint8_t payload[Targetted::kMaxSize];
    const std::size_t n = encode(t, payload, sizeof payload);
    const Status s = sendMessage(Targetted::kTypeId, Targetted::kSignature, payload, n, kPriorityTunnel);
    if (!s.isOk()) result = s;
  }
  return result;
}

bool DroneCanNode::tunnelFor(const Transfer& t, Targetted& out, const TunnelMatch& match) noexcept {
  if (t.meta.kind != TransferKind::kMessage || t.meta.type_id != Targetted::kTypeId) return false;
  if (!decode(t.payload, t.size, out)) {
    ++stats_.decode_errors;
    return false;
  }
  if (match.require_target && out.target_node != node_id_) {
    ++stats_.tunnel_other;
    return false;
  }
  if (out.serial_id != match.serial_id) {
    ++stats_.tunnel_wrong_serial;
    return false;
  }
  ++stats_.tunnel_rx;
  return true;
}

bool DroneCanNode::poll(Transfer& out) noexcept {
  CanFrame f;
  while (bus_.receive(f)) {
    if (rx_.accept(f, out) != Reassembler::Outcome::kComplete) continue;
    if (out.meta.kind == TransferKind::kRequest && out.meta.type_id == GetNodeInfoResponse::kTypeId) {
      std::uint8_t buf[GetNodeInfoResponse::kMaxSize];
      const std::size_t n = encode(info_, buf, sizeof buf);
      TransferMeta m;
      m.kind = TransferKind::kResponse;
      m.priority = out.meta.priority;
      m.type_id = GetNodeInfoResponse::kTypeId;
      m.source = node_id_;
      m.destination = out.meta.source;
      m.transfer_id = out.meta.transfer_id;  // a response repeats the request's transfer id
      if (sendTransfer(m, GetNodeInfoResponse::kSignature, buf, n).isOk()) ++stats_.node_info_answered;
      continue;
    }
    return true;
  }
  bus_.flush();
  return false;
}

}  // namespace snbv::dronecan
