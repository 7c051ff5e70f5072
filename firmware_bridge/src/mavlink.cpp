#include "snbv/firmware_bridge/mavlink.hpp"

#include <algorithm>
#include <bit>
#include <cstring>

#include "snbv/firmware_bridge/crc.hpp"

namespace snbv::mavlink {
namespace {

// CRC_EXTRA and lengths from MAVLink's common.xml (as generated into the C library's
// MAVLINK_MSG_ID_<NAME>_CRC / _MIN_LEN / _LEN).
constexpr MessageInfo kMessages[] = {
    {0, 50, 9, 9, "HEARTBEAT"},
    {1, 124, 31, 43, "SYS_STATUS"},
    {31, 246, 32, 48, "ATTITUDE_QUATERNION"},
    {32, 185, 28, 28, "LOCAL_POSITION_NED"},
    {76, 152, 33, 33, "COMMAND_LONG"},
    {77, 143, 3, 10, "COMMAND_ACK"},
    {84, 143, 53, 53, "SET_POSITION_TARGET_LOCAL_NED"},
    {85, 140, 51, 51, "POSITION_TARGET_LOCAL_NED"},
    {111, 34, 16, 18, "TIMESYNC"},
    {253, 83, 51, 54, "STATUSTEXT"},
};

// Little-endian field access (MAVLink is little-endian on the wire).
template <typename T>
void put(std::uint8_t* p, std::size_t offset, T v) noexcept {
  std::uint8_t b[sizeof(T)];
  std::memcpy(b, &v, sizeof(T));
  if constexpr (std::endian::native == std::endian::big) std::reverse(b, b + sizeof(T));
  std::memcpy(p + offset, b, sizeof(T));
}
template <typename T>
T get(const std::uint8_t* p, std::size_t offset) noexcept {
  std::uint8_t b[sizeof(T)];
  std::memcpy(b, p + offset, sizeof(T));
  if constexpr (std::endian::native == std::endian::big) std::reverse(b, b + sizeof(T));
  T v;
  std::memcpy(&v, b, sizeof(T));
  return v;
}

void putTarget(const PositionTarget& m, std::uint8_t* out) noexcept {
  put(out, 0, m.time_boot_ms);
  const float f[11] = {m.x, m.y, m.z, m.vx, m.vy, m.vz, m.afx, m.afy, m.afz, m.yaw, m.yaw_rate};
  for (std::size_t i = 0; i < 11; ++i) put(out, 4 + 4 * i, f[i]);
  put(out, 48, m.type_mask);
}
void getTarget(const std::uint8_t* p, PositionTarget& m) noexcept {
  m.time_boot_ms = get<std::uint32_t>(p, 0);
  float* f[11] = {&m.x, &m.y, &m.z, &m.vx, &m.vy, &m.vz, &m.afx, &m.afy, &m.afz, &m.yaw, &m.yaw_rate};
  for (std::size_t i = 0; i < 11; ++i) *f[i] = get<float>(p, 4 + 4 * i);
  m.type_mask = get<std::uint16_t>(p, 48);
}

}  // namespace

const MessageInfo* messageInfo(std::uint32_t id) noexcept {
  for (const MessageInfo& m : kMessages) {
    if (m.id == id) return &m;
  }
  return nullptr;
}

std::size_t encodeFrame(const Header& h, const std::uint8_t* payload, std::size_t payload_len,
                        std::uint8_t* out, std::size_t capacity) noexcept {
  const MessageInfo* info = messageInfo(h.msgid);
  if (info == nullptr || payload_len > kMaxPayload || (payload_len > 0 && payload == nullptr)) return 0;
  std::size_t len = payload_len;
  while (len > 1 && payload[len - 1] == 0) --len;  // MAVLink 2 truncation keeps one byte
  const std::size_t size = kHeaderSize + len + kChecksumSize;
  if (capacity < size) return 0;
  out[0] = kStx;
  out[1] = static_cast<std::uint8_t>(len);
  out[2] = 0;  // we never sign
  out[3] = h.compat_flags;
  out[4] = h.seq;
  out[5] = h.sysid;
  out[6] = h.compid;
  out[7] = static_cast<std::uint8_t>(h.msgid & 0xFF);
  out[8] = static_cast<std::uint8_t>((h.msgid >> 8) & 0xFF);
  out[9] = static_cast<std::uint8_t>((h.msgid >> 16) & 0xFF);
  if (len > 0) std::memcpy(out + kHeaderSize, payload, len);
  std::uint16_t crc = crc16Mcrf4xx(out + 1, kHeaderSize - 1 + len);
  crc = crc16Mcrf4xxByte(info->crc_extra, crc);
  out[kHeaderSize + len] = static_cast<std::uint8_t>(crc & 0xFF);
  out[kHeaderSize + len + 1] = static_cast<std::uint8_t>(crc >> 8);
  return size;
}

std::size_t pack(const Heartbeat& m, std::uint8_t* out) noexcept {
  std::memset(out, 0, 9);
  put(out, 0, m.custom_mode);
  out[4] = m.type;
  out[5] = m.autopilot;
  out[6] = m.base_mode;
  out[7] = m.system_status;
  out[8] = m.mavlink_version;
  return 9;
}
bool unpack(const Frame& f, Heartbeat& m) noexcept {
  if (f.header.msgid != Heartbeat::kId) return false;
  const std::uint8_t* p = f.payload.data();
  m.custom_mode = get<std::uint32_t>(p, 0);
  m.type = p[4];
  m.autopilot = p[5];
  m.base_mode = p[6];
  m.system_status = p[7];
  m.mavlink_version = p[8];
  return true;
}

std::size_t pack(const SysStatus& m, std::uint8_t* out) noexcept {
  std::memset(out, 0, 43);
  put(out, 0, m.sensors_present);
  put(out, 4, m.sensors_enabled);
  put(out, 8, m.sensors_health);
  put(out, 12, m.load);
  put(out, 14, m.voltage_battery_mv);
  put(out, 16, m.current_battery_ca);
  put(out, 18, m.drop_rate_comm);
  put(out, 20, m.errors_comm);
  for (std::size_t i = 0; i < 4; ++i) put(out, 22 + 2 * i, m.errors_count[i]);
  put(out, 30, m.battery_remaining);
  put(out, 31, m.sensors_present_extended);
  put(out, 35, m.sensors_enabled_extended);
  put(out, 39, m.sensors_health_extended);
  return 43;
}
bool unpack(const Frame& f, SysStatus& m) noexcept {
  if (f.header.msgid != SysStatus::kId) return false;
  const std::uint8_t* p = f.payload.data();
  m.sensors_present = get<std::uint32_t>(p, 0);
  m.sensors_enabled = get<std::uint32_t>(p, 4);
  m.sensors_health = get<std::uint32_t>(p, 8);
  m.load = get<std::uint16_t>(p, 12);
  m.voltage_battery_mv = get<std::uint16_t>(p, 14);
  m.current_battery_ca = get<std::int16_t>(p, 16);
  m.drop_rate_comm = get<std::uint16_t>(p, 18);
  m.errors_comm = get<std::uint16_t>(p, 20);
  for (std::size_t i = 0; i < 4; ++i) m.errors_count[i] = get<std::uint16_t>(p, 22 + 2 * i);
  m.battery_remaining = get<std::int8_t>(p, 30);
  m.sensors_present_extended = get<std::uint32_t>(p, 31);
  m.sensors_enabled_extended = get<std::uint32_t>(p, 35);
  m.sensors_health_extended = get<std::uint32_t>(p, 39);
  return true;
}

std::size_t pack(const CommandLong& m, std::uint8_t* out) noexcept {
  for (std::size_t i = 0; i < 7; ++i) put(out, 4 * i, m.param[i]);
  put(out, 28, m.command);
  out[30] = m.target_system;
  out[31] = m.target_component;
  out[32] = m.confirmation;
  return 33;
}
bool unpack(const Frame& f, CommandLong& m) noexcept {
  if (f.header.msgid != CommandLong::kId) return false;
  const std::uint8_t* p = f.payload.data();
  for (std::size_t i = 0; i < 7; ++i) m.param[i] = get<float>(p, 4 * i);
  m.command = get<std::uint16_t>(p, 28);
  m.target_system = p[30];
  m.target_component = p[31];
  m.confirmation = p[32];
  return true;
}

std::size_t pack(const CommandAck& m, std::uint8_t* out) noexcept {
  put(out, 0, m.command);
  out[2] = m.result;
  out[3] = m.progress;
  put(out, 4, m.result_param2);
  out[8] = m.target_system;
  out[9] = m.target_component;
  return 10;
}
bool unpack(const Frame& f, CommandAck& m) noexcept {
  if (f.header.msgid != CommandAck::kId) return false;
  const std::uint8_t* p = f.payload.data();
  m.command = get<std::uint16_t>(p, 0);
  m.result = p[2];
  m.progress = p[3];
  m.result_param2 = get<std::int32_t>(p, 4);
  m.target_system = p[8];
  m.target_component = p[9];
  return true;
}

std::size_t pack(const LocalPositionNed& m, std::uint8_t* out) noexcept {
  put(out, 0, m.time_boot_ms);
  const float v[6] = {m.x, m.y, m.z, m.vx, m.vy, m.vz};
  for (std::size_t i = 0; i < 6; ++i) put(out, 4 + 4 * i, v[i]);
  return 28;
}
bool unpack(const Frame& f, LocalPositionNed& m) noexcept {
  if (f.header.msgid != LocalPositionNed::kId) return false;
  const std::uint8_t* p = f.payload.data();
  m.time_boot_ms = get<std::uint32_t>(p, 0);
  float* v[6] = {&m.x, &m.y, &m.z, &m.vx, &m.vy, &m.vz};
  for (std::size_t i = 0; i < 6; ++i) *v[i] = get<float>(p, 4 + 4 * i);
  return true;
}

std::size_t pack(const AttitudeQuaternion& m, std::uint8_t* out) noexcept {
  put(out, 0, m.time_boot_ms);
  const float v[7] = {m.q1, m.q2, m.q3, m.q4, m.rollspeed, m.pitchspeed, m.yawspeed};
  for (std::size_t i = 0; i < 7; ++i) put(out, 4 + 4 * i, v[i]);
  for (std::size_t i = 0; i < 4; ++i) put(out, 32 + 4 * i, m.repr_offset_q[i]);
  return 48;
}
bool unpack(const Frame& f, AttitudeQuaternion& m) noexcept {
  if (f.header.msgid != AttitudeQuaternion::kId) return false;
  const std::uint8_t* p = f.payload.data();
  m.time_boot_ms = get<std::uint32_t>(p, 0);
  float* v[7] = {&m.q1, &m.q2, &m.q3, &m.q4, &m.rollspeed, &m.pitchspeed, &m.yawspeed};
  for (std::size_t i = 0; i < 7; ++i) *v[i] = get<float>(p, 4 + 4 * i);
  for (std::size_t i = 0; i < 4; ++i) m.repr_offset_q[i] = get<float>(p, 32 + 4 * i);
  return true;
}

std::size_t pack(const SetPositionTargetLocalNed& m, std::uint8_t* out) noexcept {
  putTarget(m, out);
  out[50] = m.target_system;
  out[51] = m.target_component;
  out[52] = m.coordinate_frame;
  return 53;
}
bool unpack(const Frame& f, SetPositionTargetLocalNed& m) noexcept {
  if (f.header.msgid != SetPositionTargetLocalNed::kId) return false;
  getTarget(f.payload.data(), m);
  m.target_system = f.payload[50];
  m.target_component = f.payload[51];
  m.coordinate_frame = f.payload[52];
  return true;
}

std::size_t pack(const PositionTargetLocalNed& m, std::uint8_t* out) noexcept {
  putTarget(m, out);
  out[50] = m.coordinate_frame;
  return 51;
}
bool unpack(const Frame& f, PositionTargetLocalNed& m) noexcept {
  if (f.header.msgid != PositionTargetLocalNed::kId) return false;
  getTarget(f.payload.data(), m);
  m.coordinate_frame = f.payload[50];
  return true;
}

std::size_t pack(const Timesync& m, std::uint8_t* out) noexcept {
  put(out, 0, m.tc1);
  put(out, 8, m.ts1);
  out[16] = m.target_system;
  out[17] = m.target_component;
  return 18;
}
bool unpack(const Frame& f, Timesync& m) noexcept {
  if (f.header.msgid != Timesync::kId) return false;
  const std::uint8_t* p = f.payload.data();
  m.tc1 = get<std::int64_t>(p, 0);
  m.ts1 = get<std::int64_t>(p, 8);
  m.target_system = p[16];
  m.target_component = p[17];
  return true;
}

std::size_t pack(const StatusText& m, std::uint8_t* out) noexcept {
  out[0] = m.severity;
  std::memcpy(out + 1, m.text.data(), m.text.size());
  put(out, 51, m.id);
  out[53] = m.chunk_seq;
  return 54;
}
bool unpack(const Frame& f, StatusText& m) noexcept {
  if (f.header.msgid != StatusText::kId) return false;
  m.severity = f.payload[0];
  std::memcpy(m.text.data(), f.payload.data() + 1, m.text.size());
  m.id = get<std::uint16_t>(f.payload.data(), 51);
  m.chunk_seq = f.payload[53];
  return true;
}

void Parser::push(const std::uint8_t* data, std::size_t size) noexcept {
  stats_.bytes += size;
  if (size > kBuffer) {  // keep only the newest kBuffer bytes
    stats_.overflow_bytes += size - kBuffer + (end_ - begin_);
    data += size - kBuffer;
    size = kBuffer;
    begin_ = end_ = 0;
  }
  if (end_ + size > kBuffer) {
    const std::size_t held = end_ - begin_;
    std::memmove(buf_.data(), buf_.data() + begin_, held);
    begin_ = 0;
    end_ = held;
    if (end_ + size > kBuffer) {
      const std::size_t drop = end_ + size - kBuffer;
      stats_.overflow_bytes += drop;
      std::memmove(buf_.data(), buf_.data() + drop, end_ - drop);
      end_ -= drop;
    }
  }
  std::memcpy(buf_.data() + end_, data, size);
  end_ += size;
}

void Parser::trackSequence(const Header& h) noexcept {
  SeqSlot* free_slot = nullptr;
  for (SeqSlot& s : seq_) {
    if (s.used && s.sysid == h.sysid && s.compid == h.compid) {
      stats_.seq_lost += static_cast<std::uint8_t>(h.seq - s.last - 1);
      s.last = h.seq;
      return;
    }
    if (!s.used && free_slot == nullptr) free_slot = &s;
  }
  if (free_slot == nullptr) free_slot = &seq_[h.seq % seq_.size()];
  *free_slot = SeqSlot{true, h.sysid, h.compid, h.seq};
}

bool Parser::poll(Frame& out) noexcept {
  while (true) {
    while (begin_ < end_ && buf_[begin_] != kStx) {
      ++begin_;
      ++stats_.garbage_bytes;
    }
    if (end_ - begin_ < kHeaderSize) {
      if (begin_ == end_) begin_ = end_ = 0;
      return false;
    }
    const std::uint8_t* p = buf_.data() + begin_;
    const std::size_t len = p[1];
    const std::uint8_t incompat = p[2];
    if ((incompat & ~kIncompatSigned) != 0) {
      ++stats_.unsupported_flags;
      ++begin_;
      continue;
    }
    const std::size_t total =
        kHeaderSize + len + kChecksumSize + ((incompat & kIncompatSigned) != 0 ? kSignatureSize : 0);
    const std::uint32_t msgid = p[7] | (std::uint32_t{p[8]} << 8) | (std::uint32_t{p[9]} << 16);
    const MessageInfo* info = messageInfo(msgid);
    if (info == nullptr) {
      ++stats_.unknown_msgid;  // cannot check it: resynchronise past this STX
      ++begin_;
      continue;
    }
    if (end_ - begin_ < total) return false;
    std::uint16_t crc = crc16Mcrf4xx(p + 1, kHeaderSize - 1 + len);
    crc = crc16Mcrf4xxByte(info->crc_extra, crc);
    const std::uint16_t wire =
        static_cast<std::uint16_t>(p[kHeaderSize + len] | (p[kHeaderSize + len + 1] << 8));
    if (crc != wire) {
      ++stats_.bad_crc;
      ++begin_;
      continue;
    }
    out.header.incompat_flags = incompat;
    out.header.compat_flags = p[3];
    out.header.seq = p[4];
    out.header.sysid = p[5];
    out.header.compid = p[6];
    out.header.msgid = msgid;
    out.len = static_cast<std::uint8_t>(len);
    std::memcpy(out.payload.data(), p + kHeaderSize, len);
    std::memset(out.payload.data() + len, 0, kMaxPayload - len);
    if ((incompat & kIncompatSigned) != 0) ++stats_.signed_frames;
    begin_ += total;
    ++stats_.frames;
    trackSequence(out.header);
    return true;
  }
}

}  // namespace snbv::mavlink
