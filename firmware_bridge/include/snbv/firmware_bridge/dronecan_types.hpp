#pragma once
/// Codecs for the DroneCAN data types the link uses (CAN.md "Types used"). Encoders write
/// into caller buffers and return the payload size (0: does not fit); decoders validate
/// and return false on short or inconsistent input, never read past `size`.
/// All allocation-free, O(payload), any thread.

#include <array>
#include <cstddef>
#include <cstdint>

#include "snbv/firmware_bridge/dronecan.hpp"

namespace snbv::dronecan {

/// uavcan.protocol.NodeStatus (341): heartbeat of every node, >= 1 Hz.
struct NodeStatus {
  static constexpr std::uint16_t kTypeId = 341;
  static constexpr std::uint64_t kSignature = 0x0F0868D0C1A7C6F1ull;
  static constexpr std::size_t kMaxSize = 7;
  enum Health : std::uint8_t { kOk = 0, kWarning = 1, kError = 2, kCritical = 3 };
  enum Mode : std::uint8_t {
    kOperational = 0,
    kInitialization = 1,
    kMaintenance = 2,
    kSoftwareUpdate = 3,
    kOffline = 7
  };

  std::uint32_t uptime_sec = 0;
  std::uint8_t health = kOk;         ///< 2 bits
  std::uint8_t mode = kOperational;  ///< 3 bits
  std::uint8_t sub_mode = 0;         ///< 3 bits
  std::uint16_t vendor_specific_status_code = 0;
};
[[nodiscard]] std::size_t encode(const NodeStatus& m, std::uint8_t* out, std::size_t capacity) noexcept;
[[nodiscard]] bool decode(const std::uint8_t* in, std::size_t size, NodeStatus& m) noexcept;

/// uavcan.protocol.GetNodeInfo (service 1). The request is empty.
struct GetNodeInfoResponse {
  static constexpr std::uint16_t kTypeId = 1;
  static constexpr std::uint64_t kSignature = 0xEE468A8121C46A9Eull;
  static constexpr std::size_t kMaxSize = 7 + 15 + 2 + 16 + 1 + 255 + 80;

  NodeStatus status;
  struct {
    std::uint8_t major = 0;
    std::uint8_t minor = 0;
    std::uint8_t optional_field_flags = 0;  ///< bit 0: vcs_commit valid, bit 1: image_crc valid
    std::uint32_t vcs_commit = 0;
    std::uint64_t image_crc = 0;
  } software;
  struct {
    std::uint8_t major = 0;
    std::uint8_t minor = 0;
    std::array<std::uint8_t, 16> unique_id{};
    std::uint8_t coa_len = 0;  ///< certificate_of_authenticity length (<= 255)
    std::array<std::uint8_t, 255> coa{};
  } hardware;
  std::uint8_t name_len = 0;  ///< <= 80
  std::array<char, 80> name{};
};
/// Classic CAN: the name is the tail array (no length prefix).
[[nodiscard]] std::size_t encode(const GetNodeInfoResponse& m, std::uint8_t* out, std::size_t capacity,
                                 bool tail_array_optimization = true) noexcept;
[[nodiscard]] bool decode(const std::uint8_t* in, std::size_t size, GetNodeInfoResponse& m,
                          bool tail_array_optimization = true) noexcept;

/// uavcan.tunnel.Targetted (3001): a chunk of a byte stream (MAVLink 2 here) for one node.
struct Targetted {
  static constexpr std::uint16_t kTypeId = 3001;
  static constexpr std::uint64_t kSignature = 0xB138E7EA72A2A2E9ull;
  static constexpr std::size_t kMaxBuffer = 120;
  static constexpr std::size_t kMaxSize = 6 + 1 + kMaxBuffer;
  /// uavcan.tunnel.Protocol values. ArduPilot's DroneCAN serial port sends UNDEFINED (255)
  /// and ignores the field on receipt (AP_DroneCAN_serial.cpp).
  static constexpr std::uint8_t kProtocolMavlink = 0;
  static constexpr std::uint8_t kProtocolMavlink2 = 1;
  static constexpr std::uint8_t kProtocolUndefined = 255;
  static constexpr std::uint8_t kOptionLockPort = 1;
  static constexpr std::int8_t kMinSerialId = -16;  ///< int5
  static constexpr std::int8_t kMaxSerialId = 15;

  std::uint8_t protocol = kProtocolMavlink2;  ///< uavcan.tunnel.Protocol
  std::uint8_t target_node = 0;               ///< 7 bits
  std::int8_t serial_id = -1;                 ///< 5 bits, signed (int5)
  std::uint8_t options = 0;                   ///< 4 bits (1: lock port)
  std::uint32_t baudrate = 0;                 ///< 24 bits (0: unchanged)
  std::uint8_t buffer_len = 0;
  std::array<std::uint8_t, kMaxBuffer> buffer{};
};
[[nodiscard]] std::size_t encode(const Targetted& m, std::uint8_t* out, std::size_t capacity,
                                 bool tail_array_optimization = true) noexcept;
[[nodiscard]] bool decode(const std::uint8_t* in, std::size_t size, Targetted& m,
                          bool tail_array_optimization = true) noexcept;

/// uavcan.equipment.safety.ArmingStatus (1100).
struct ArmingStatus {
  static constexpr std::uint16_t kTypeId = 1100;
  static constexpr std::uint64_t kSignature = 0x8700F375556A8003ull;
  static constexpr std::size_t kMaxSize = 1;
  static constexpr std::uint8_t kDisarmed = 0;
  static constexpr std::uint8_t kFullyArmed = 255;
  std::uint8_t status = kDisarmed;
};
[[nodiscard]] std::size_t encode(const ArmingStatus& m, std::uint8_t* out, std::size_t capacity) noexcept;
[[nodiscard]] bool decode(const std::uint8_t* in, std::size_t size, ArmingStatus& m) noexcept;

/// The table of the four types above, for a Reassembler.
[[nodiscard]] const TypeEntry* linkTypes(std::size_t& count) noexcept;

}  // namespace snbv::dronecan
