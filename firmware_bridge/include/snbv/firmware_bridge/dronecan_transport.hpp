#pragma once
/// DroneCanTransport: the LinkTransport of MAVLink 2 inside uavcan.tunnel.Targetted over a
/// CanBus (CAN.md), the DroneCAN-specific part of the link:
///  - sends each frame to `autopilot_node_id` on `serial_id` (the autopilot's
///    CAN_D1_UC_S1_IDX); accepts tunnel transfers only from that node on that serial_id,
///    whatever their protocol field (ArduPilot sends UNDEFINED, 255);
///  - reports the autopilot's NodeStatus uptime and health and its ArmingStatus;
///  - sends our NodeStatus at `node_status_rate_hz` with the health the link gives (never
///    lowered for the link: ArduPilot's pre-arm check refuses to arm while a node is not OK)
///    and the link state in vendor_specific_status_code; answers GetNodeInfo.
/// Allocation-free after construction; the link thread only.

#include "snbv/firmware_bridge/can_bus.hpp"
#include "snbv/firmware_bridge/config.hpp"
#include "snbv/firmware_bridge/dronecan_node.hpp"
#include "snbv/firmware_bridge/link_transport.hpp"

namespace snbv {

class DroneCanTransport final : public LinkTransport {
 public:
  /// `bus` outlives the transport (opened by the caller).
  DroneCanTransport(const LinkConfig& config, CanBus& bus) noexcept;

  [[nodiscard]] Status sendFrame(const std::uint8_t* frame, std::size_t size) noexcept override;
  void poll(TransportEvents& events, TimePoint now) noexcept override;
  void report(const LocalReport& report, TimePoint now) noexcept override;
  [[nodiscard]] TransportStats stats() const noexcept override;
  [[nodiscard]] const char* name() const noexcept override { return "dronecan"; }

  [[nodiscard]] const dronecan::DroneCanNode& node() const noexcept { return node_; }
  [[nodiscard]] const CanBus& bus() const noexcept { return bus_; }

 private:
  CanBus& bus_;
  dronecan::DroneCanNode node_;
  std::uint8_t autopilot_node_;
  std::int8_t serial_id_;
  Duration node_status_period_;
  bool started_ = false;
  TimePoint next_node_status_{};
  std::uint64_t frames_sent_ = 0;
  std::uint64_t frames_failed_ = 0;
  std::uint64_t bytes_sent_ = 0;
  std::uint64_t bytes_received_ = 0;
};

}  // namespace snbv
