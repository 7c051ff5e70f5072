#pragma once
/// MAVLink 2 codec for the messages the link needs (CAN.md), with CRC_EXTRA, lengths and
/// field layout of MAVLink's common.xml (fields sorted by type size, extensions last, as
/// MAVLink serialises them), payload trailing-zero truncation, CRC-16/MCRF4XX, and a
/// stream parser that reassembles frames from tunnel chunks, resynchronises on garbage
/// and counts every rejection. Allocation-free; one object per thread.

#include <array>
#include <cstddef>
#include <cstdint>

namespace snbv::mavlink {

inline constexpr std::uint8_t kStx = 0xFD;
inline constexpr std::size_t kHeaderSize = 10;  ///< STX..msgid
inline constexpr std::size_t kChecksumSize = 2;
inline constexpr std::size_t kSignatureSize = 13;
inline constexpr std::size_t kMaxPayload = 255;
inline constexpr std::size_t kMaxFrame = kHeaderSize + kMaxPayload + kChecksumSize + kSignatureSize;
inline constexpr std::uint8_t kIncompatSigned = 0x01;

/// What the codec knows about one message id.
struct MessageInfo {
  std::uint32_t id;
  std::uint8_t crc_extra;
  std::uint8_t min_len;  ///< base fields (MAVLink 1 length)
  std::uint8_t max_len;  ///< with the extension fields
  const char* name;
};
/// nullptr for ids this codec does not know.
[[nodiscard]] const MessageInfo* messageInfo(std::uint32_t id) noexcept;

struct Header {
  std::uint8_t incompat_flags = 0;
  std::uint8_t compat_flags = 0;
  std::uint8_t seq = 0;
  std::uint8_t sysid = 0;
  std::uint8_t compid = 0;
  std::uint32_t msgid = 0;  ///< 24 bits
};

/// One received frame. `payload` is zero-filled past `len` (MAVLink 2 truncation).
struct Frame {
  Header header;
  std::uint8_t len = 0;  ///< payload bytes on the wire
  std::array<std::uint8_t, kMaxPayload> payload{};
};

/// Serialises a frame: header, `payload` with trailing zeros removed (at least one byte
/// kept), checksum over header+payload+CRC_EXTRA. Returns the frame size, or 0 for an
/// unknown msgid, a payload longer than 255, or `capacity` too small.
[[nodiscard]] std::size_t encodeFrame(const Header& header, const std::uint8_t* payload,
                                      std::size_t payload_len, std::uint8_t* out,
                                      std::size_t capacity) noexcept;

// ---- Messages (units and frames as in common.xml; MAVLink local frame is NED) ----

enum MavResult : std::uint8_t {
  kResultAccepted = 0,
  kResultTemporarilyRejected = 1,
  kResultDenied = 2,
  kResultUnsupported = 3,
  kResultFailed = 4,
};
enum MavCmd : std::uint16_t {
  kCmdNavLand = 21,
  kCmdNavTakeoff = 22,
  kCmdDoSetMode = 176,
  kCmdComponentArmDisarm = 400,
  kCmdSetMessageInterval = 511,  ///< param1 message id, param2 interval [us] (0 default, -1 off)
};
inline constexpr std::uint8_t kModeFlagCustomModeEnabled = 1;
inline constexpr std::uint8_t kModeFlagGuidedEnabled = 8;
inline constexpr std::uint8_t kModeFlagSafetyArmed = 128;
inline constexpr std::uint8_t kFrameLocalNed = 1;
enum MavState : std::uint8_t { kStateStandby = 3, kStateActive = 4, kStateCritical = 5, kStateEmergency = 6 };
enum MavSeverity : std::uint8_t {
  kSevEmergency = 0,
  kSevCritical = 2,
  kSevWarning = 4,
  kSevNotice = 5,
  kSevInfo = 6
};

/// HEARTBEAT (0).
struct Heartbeat {
  static constexpr std::uint32_t kId = 0;
  std::uint32_t custom_mode = 0;
  std::uint8_t type = 0;           ///< MAV_TYPE (2 quadrotor, 18 onboard controller)
  std::uint8_t autopilot = 0;      ///< MAV_AUTOPILOT (3 ArduPilot, 8 invalid)
  std::uint8_t base_mode = 0;      ///< MAV_MODE_FLAG bits
  std::uint8_t system_status = 0;  ///< MAV_STATE
  std::uint8_t mavlink_version = 3;
};
/// SYS_STATUS (1), with its extensions.
struct SysStatus {
  static constexpr std::uint32_t kId = 1;
  std::uint32_t sensors_present = 0;
  std::uint32_t sensors_enabled = 0;
  std::uint32_t sensors_health = 0;
  std::uint16_t load = 0;                ///< main loop load [0.1 %]
  std::uint16_t voltage_battery_mv = 0;  ///< [mV]
  std::int16_t current_battery_ca = -1;  ///< [10 mA], -1: unknown
  std::uint16_t drop_rate_comm = 0;      ///< [0.01 %]
  std::uint16_t errors_comm = 0;
  std::array<std::uint16_t, 4> errors_count{};
  std::int8_t battery_remaining = -1;          ///< [%], -1: unknown
  std::uint32_t sensors_present_extended = 0;  ///< extension (MAV_SYS_STATUS_SENSOR_EXTENDED)
  std::uint32_t sensors_enabled_extended = 0;  ///< extension
  std::uint32_t sensors_health_extended = 0;   ///< extension
};
/// COMMAND_LONG (76).
struct CommandLong {
  static constexpr std::uint32_t kId = 76;
  std::array<float, 7> param{};
  std::uint16_t command = 0;
  std::uint8_t target_system = 0;
  std::uint8_t target_component = 0;
  std::uint8_t confirmation = 0;
};
/// COMMAND_ACK (77), with its extensions.
struct CommandAck {
  static constexpr std::uint32_t kId = 77;
  std::uint16_t command = 0;
  std::uint8_t result = 0;
  std::uint8_t progress = 0;
  std::int32_t result_param2 = 0;
  std::uint8_t target_system = 0;
  std::uint8_t target_component = 0;
};
/// LOCAL_POSITION_NED (32): [m], [m/s], NED.
struct LocalPositionNed {
  static constexpr std::uint32_t kId = 32;
  std::uint32_t time_boot_ms = 0;
  float x = 0, y = 0, z = 0, vx = 0, vy = 0, vz = 0;
};
/// ATTITUDE_QUATERNION (31): q (w, x, y, z) rotates FRD body vectors into NED; rates [rad/s] in FRD.
struct AttitudeQuaternion {
  static constexpr std::uint32_t kId = 31;
  std::uint32_t time_boot_ms = 0;
  float q1 = 1, q2 = 0, q3 = 0, q4 = 0;
  float rollspeed = 0, pitchspeed = 0, yawspeed = 0;
  std::array<float, 4> repr_offset_q{};  ///< extension
};
/// TIMESYNC (111): a request has tc1 = 0 and ts1 = the sender's time [ns]; the answer echoes
/// ts1 and puts the responder's time [ns] in tc1 (ArduPilot: AP_HAL::micros64() * 1000, time
/// since its boot; GCS_Common.cpp handle_timesync). target_* are extensions (MAVLink 2).
struct Timesync {
  static constexpr std::uint32_t kId = 111;
  std::int64_t tc1 = 0;
  std::int64_t ts1 = 0;
  std::uint8_t target_system = 0;     ///< extension
  std::uint8_t target_component = 0;  ///< extension
};
/// Type-mask bits of the position-target messages: a set bit means "ignore".
enum PositionTargetMask : std::uint16_t {
  kIgnorePx = 1u << 0,
  kIgnorePy = 1u << 1,
  kIgnorePz = 1u << 2,
  kIgnoreVx = 1u << 3,
  kIgnoreVy = 1u << 4,
  kIgnoreVz = 1u << 5,
  kIgnoreAx = 1u << 6,
  kIgnoreAy = 1u << 7,
  kIgnoreAz = 1u << 8,
  kForceSetpoint = 1u << 9,
  kIgnoreYaw = 1u << 10,
  kIgnoreYawRate = 1u << 11,
  kIgnorePosition = kIgnorePx | kIgnorePy | kIgnorePz,
  kIgnoreVelocity = kIgnoreVx | kIgnoreVy | kIgnoreVz,
  kIgnoreAccel = kIgnoreAx | kIgnoreAy | kIgnoreAz,
};
/// SET_POSITION_TARGET_LOCAL_NED (84) / POSITION_TARGET_LOCAL_NED (85): NED, [m], [m/s],
/// [m/s^2], yaw [rad] from north towards east, yaw rate [rad/s].
struct PositionTarget {
  std::uint32_t time_boot_ms = 0;
  float x = 0, y = 0, z = 0, vx = 0, vy = 0, vz = 0, afx = 0, afy = 0, afz = 0, yaw = 0, yaw_rate = 0;
  std::uint16_t type_mask = 0;
  std::uint8_t coordinate_frame = kFrameLocalNed;
};
struct SetPositionTargetLocalNed : PositionTarget {
  static constexpr std::uint32_t kId = 84;
  std::uint8_t target_system = 0;
  std::uint8_t target_component = 0;
};
struct PositionTargetLocalNed : PositionTarget {
  static constexpr std::uint32_t kId = 85;
};
/// STATUSTEXT (253): text is NUL-padded, not necessarily NUL-terminated.
struct StatusText {
  static constexpr std::uint32_t kId = 253;
  std::uint8_t severity = kSevInfo;
  std::array<char, 50> text{};
  std::uint16_t id = 0;        ///< extension
  std::uint8_t chunk_seq = 0;  ///< extension
};

/// Writes the full (untruncated) payload of `m`; returns its length. `out` holds 255 bytes.
std::size_t pack(const Heartbeat& m, std::uint8_t* out) noexcept;
std::size_t pack(const SysStatus& m, std::uint8_t* out) noexcept;
std::size_t pack(const CommandLong& m, std::uint8_t* out) noexcept;
std::size_t pack(const CommandAck& m, std::uint8_t* out) noexcept;
std::size_t pack(const LocalPositionNed& m, std::uint8_t* out) noexcept;
std::size_t pack(const AttitudeQuaternion& m, std::uint8_t* out) noexcept;
std::size_t pack(const SetPositionTargetLocalNed& m, std::uint8_t* out) noexcept;
std::size_t pack(const PositionTargetLocalNed& m, std::uint8_t* out) noexcept;
std::size_t pack(const StatusText& m, std::uint8_t* out) noexcept;
std::size_t pack(const Timesync& m, std::uint8_t* out) noexcept;

/// Reads `m` from a frame; false when the frame is another message.
[[nodiscard]] bool unpack(const Frame& f, Heartbeat& m) noexcept;
[[nodiscard]] bool unpack(const Frame& f, SysStatus& m) noexcept;
[[nodiscard]] bool unpack(const Frame& f, CommandLong& m) noexcept;
[[nodiscard]] bool unpack(const Frame& f, CommandAck& m) noexcept;
[[nodiscard]] bool unpack(const Frame& f, LocalPositionNed& m) noexcept;
[[nodiscard]] bool unpack(const Frame& f, AttitudeQuaternion& m) noexcept;
[[nodiscard]] bool unpack(const Frame& f, SetPositionTargetLocalNed& m) noexcept;
[[nodiscard]] bool unpack(const Frame& f, PositionTargetLocalNed& m) noexcept;
[[nodiscard]] bool unpack(const Frame& f, StatusText& m) noexcept;
[[nodiscard]] bool unpack(const Frame& f, Timesync& m) noexcept;

/// Builds frames with this system's ids and a running sequence number.
class Sender {
 public:
  Sender(std::uint8_t sysid, std::uint8_t compid) noexcept : sysid_(sysid), compid_(compid) {}
  /// Serialises `m` into `out` (kMaxFrame bytes suffice); returns the frame size.
  template <typename M>
  std::size_t write(const M& m, std::uint8_t* out, std::size_t capacity) noexcept {
    std::uint8_t payload[kMaxPayload];
    const std::size_t n = pack(m, payload);
    Header h;
    h.seq = seq_;
    h.sysid = sysid_;
    h.compid = compid_;
    h.msgid = M::kId;
    const std::size_t size = encodeFrame(h, payload, n, out, capacity);
    if (size != 0) ++seq_;
    return size;
  }
  [[nodiscard]] std::uint8_t nextSeq() const noexcept { return seq_; }

 private:
  std::uint8_t sysid_;
  std::uint8_t compid_;
  std::uint8_t seq_ = 0;
};

struct ParserStats {
  std::uint64_t bytes = 0;              ///< bytes pushed
  std::uint64_t frames = 0;             ///< valid frames delivered
  std::uint64_t garbage_bytes = 0;      ///< bytes skipped while looking for STX
  std::uint64_t bad_crc = 0;            ///< frames with a wrong checksum (resynchronised)
  std::uint64_t unknown_msgid = 0;      ///< frames whose id we cannot check (skipped)
  std::uint64_t unsupported_flags = 0;  ///< unknown incompat flags
  std::uint64_t signed_frames = 0;      ///< delivered frames that carried a signature (not verified)
  std::uint64_t overflow_bytes = 0;     ///< bytes dropped because the caller pushed faster than it polled
  std::uint64_t seq_lost = 0;           ///< frames missing according to sequence numbers
};

/// Byte-stream parser: push() chunks in any split, then poll() frames until it returns
/// false. Fixed 1 KiB buffer; O(bytes) amortised, allocation-free, never reads past the
/// bytes it holds.
class Parser {
 public:
  /// Appends bytes; if the buffer is full the oldest bytes are dropped (counted).
  void push(const std::uint8_t* data, std::size_t size) noexcept;
  /// Next valid frame, or false when the buffered bytes hold none yet.
  [[nodiscard]] bool poll(Frame& out) noexcept;
  [[nodiscard]] const ParserStats& stats() const noexcept { return stats_; }
  [[nodiscard]] std::size_t buffered() const noexcept { return end_ - begin_; }

 private:
  static constexpr std::size_t kBuffer = 1024;
  void trackSequence(const Header& h) noexcept;

  std::array<std::uint8_t, kBuffer> buf_{};
  std::size_t begin_ = 0;
  std::size_t end_ = 0;
  struct SeqSlot {
    bool used = false;
    std::uint8_t sysid = 0;
    std::uint8_t compid = 0;
    std::uint8_t last = 0;
  };
  std::array<SeqSlot, 8> seq_{};
  ParserStats stats_{};
};

}  // namespace snbv::mavlink
