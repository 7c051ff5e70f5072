#include "snbv/firmware_bridge/dronecan_types.hpp"

namespace snbv::dronecan {
namespace {

void putStatus(BitWriter& w, const NodeStatus& m) noexcept {
  w.put(m.uptime_sec, 32);
  w.put(m.health, 2);
  w.put(m.mode, 3);
  w.put(m.sub_mode, 3);
  w.put(m.vendor_specific_status_code, 16);
}

void getStatus(BitReader& r, NodeStatus& m) noexcept {
  m.uptime_sec = static_cast<std::uint32_t>(r.get(32));
  m.health = static_cast<std::uint8_t>(r.get(2));
  m.mode = static_cast<std::uint8_t>(r.get(3));
  m.sub_mode = static_cast<std::uint8_t>(r.get(3));
  m.vendor_specific_status_code = static_cast<std::uint16_t>(r.get(16));
}

}  // namespace

std::size_t encode(const NodeStatus& m, std::uint8_t* out, std::size_t capacity) noexcept {
  BitWriter w(out, capacity);
  putStatus(w, m);
  return w.ok() ? w.byteCount() : 0;
}

bool decode(const std::uint8_t* in, std::size_t size, NodeStatus& m) noexcept {
  if (size != NodeStatus::kMaxSize) return false;
  BitReader r(in, size);
  getStatus(r, m);
  return r.ok();
}

std::size_t encode(const GetNodeInfoResponse& m, std::uint8_t* out, std::size_t capacity,
                   bool tail_array_optimization) noexcept {
  if (m.name_len > m.name.size()) return 0;
  BitWriter w(out, capacity);
  putStatus(w, m.status);
  w.put(m.software.major, 8);
  w.put(m.software.minor, 8);
  w.put(m.software.optional_field_flags, 8);
  w.put(m.software.vcs_commit, 32);
  w.put(m.software.image_crc, 64);
  w.put(m.hardware.major, 8);
  w.put(m.hardware.minor, 8);
  for (std::uint8_t b : m.hardware.unique_id) w.put(b, 8);
  w.put(m.hardware.coa_len, 8);
  for (std::size_t i = 0; i < m.hardware.coa_len; ++i) w.put(m.hardware.coa[i], 8);
  if (!tail_array_optimization) w.put(m.name_len, 7);
  for (std::size_t i = 0; i < m.name_len; ++i) w.put(static_cast<std::uint8_t>(m.name[i]), 8);
  return w.ok() ? w.byteCount() : 0;
}

bool decode(const std::uint8_t* in, std::size_t size, GetNodeInfoResponse& m,
            bool tail_array_optimization) noexcept {
  BitReader r(in, size);
  getStatus(r, m.status);
  m.software.major = static_cast<std::uint8_t>(r.get(8));
  m.software.minor = static_cast<std::uint8_t>(r.get(8));
  m.software.optional_field_flags = static_cast<std::uint8_t>(r.get(8));
  m.software.vcs_commit = static_cast<std::uint32_t>(r.get(32));
  m.software.image_crc = r.get(64);
  m.hardware.major = static_cast<std::uint8_t>(r.get(8));
  m.hardware.minor = static_cast<std::uint8_t>(r.get(8));
  for (std::uint8_t& b : m.hardware.unique_id) b = static_cast<std::uint8_t>(r.get(8));
  m.hardware.coa_len = static_cast<std::uint8_t>(r.get(8));
  for (std::size_t i = 0; i < m.hardware.coa_len; ++i)
    m.hardware.coa[i] = static_cast<std::uint8_t>(r.get(8));
  if (!r.ok()) return false;
  std::size_t name_len = 0;
  if (tail_array_optimization) {
    if (r.bitsLeft() % 8 != 0) return false;
    name_len = r.bitsLeft() / 8;
  } else {
    name_len = static_cast<std::size_t>(r.get(7));
  }
  if (name_len > m.name.size()) return false;
  m.name_len = static_cast<std::uint8_t>(name_len);
  for (std::size_t i = 0; i < name_len; ++i) m.name[i] = static_cast<char>(r.get(8));
  return r.ok();
}

std::size_t encode(const Targetted& m, std::uint8_t* out, std::size_t capacity,
                   bool tail_array_optimization) noexcept {
  if (m.buffer_len > Targetted::kMaxBuffer || m.target_node > kMaxNodeId || m.serial_id < -16 ||
      m.serial_id > 15 || m.options > 15 || m.baudrate > 0xFFFFFFu) {
    return 0;
  }
  BitWriter w(out, capacity);
  w.put(m.protocol, 8);
  w.put(m.target_node, 7);
  w.put(static_cast<std::uint64_t>(static_cast<std::int64_t>(m.serial_id)) & 0x1Fu, 5);
  w.put(m.options, 4);
  w.put(m.baudrate, 24);
  if (!tail_array_optimization) w.put(m.buffer_len, 7);
  for (std::size_t i = 0; i < m.buffer_len; ++i) w.put(m.buffer[i], 8);
  return w.ok() ? w.byteCount() : 0;
}

bool decode(const std::uint8_t* in, std::size_t size, Targetted& m, bool tail_array_optimization) noexcept {
  BitReader r(in, size);
  m.protocol = static_cast<std::uint8_t>(r.get(8));
  m.target_node = static_cast<std::uint8_t>(r.get(7));
  m.serial_id = static_cast<std::int8_t>(r.getSigned(5));
  m.options = static_cast<std::uint8_t>(r.get(4));
  m.baudrate = static_cast<std::uint32_t>(r.get(24));
  if (!r.ok()) return false;
  std::size_t n = 0;
  if (tail_array_optimization) {
    n = r.bitsLeft() / 8;
  } else {
    n = static_cast<std::size_t>(r.get(7));
  }
  if (n > Targetted::kMaxBuffer) return false;
  m.buffer_len = static_cast<std::uint8_t>(n);
  for (std::size_t i = 0; i < n; ++i) m.buffer[i] = static_cast<std::uint8_t>(r.get(8));
  return r.ok();
}

std::size_t encode(const ArmingStatus& m, std::uint8_t* out, std::size_t capacity) noexcept {
  if (capacity < 1) return 0;
  out[0] = m.status;
  return 1;
}

bool decode(const std::uint8_t* in, std::size_t size, ArmingStatus& m) noexcept {
  if (size != 1) return false;
  m.status = in[0];
  return true;
}

const TypeEntry* linkTypes(std::size_t& count) noexcept {
  static constexpr TypeEntry kTypes[] = {
      {false, NodeStatus::kTypeId, NodeStatus::kSignature, NodeStatus::kMaxSize},
      {true, GetNodeInfoResponse::kTypeId, GetNodeInfoResponse::kSignature, GetNodeInfoResponse::kMaxSize},
      {false, Targetted::kTypeId, Targetted::kSignature, Targetted::kMaxSize},
      {false, ArmingStatus::kTypeId, ArmingStatus::kSignature, ArmingStatus::kMaxSize},
  };
  count = sizeof kTypes / sizeof kTypes[0];
  return kTypes;
}

}  // namespace snbv::dronecan
