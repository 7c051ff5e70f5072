#pragma once
/// DroneCAN (UAVCAN v0) transport layer on classic CAN, 29-bit identifiers (CAN.md):
/// frame identifiers, tail bytes, DSDL bit packing, multi-frame transfers with the
/// signature-seeded CRC-16/CCITT-FALSE, and a reassembler with fixed memory.
///
/// Pure code: no sockets, no clock (frame time stamps drive the session timeouts), no
/// allocation after construction. Everything here is single-threaded per object.

#include <array>
#include <cstddef>
#include <cstdint>

#include "snbv/common/clock.hpp"
#include "snbv/firmware_bridge/can_frame.hpp"

namespace snbv::dronecan {

inline constexpr std::uint8_t kMaxNodeId = 127;
inline constexpr std::uint8_t kTransferIdMask = 0x1F;
inline constexpr std::size_t kClassicPayloadPerFrame = 7;  ///< data bytes per frame besides the tail

enum class TransferKind : std::uint8_t { kMessage, kAnonymous, kRequest, kResponse };

/// Header of one transfer, as carried by the frame identifiers and tail bytes.
struct TransferMeta {
  TransferKind kind = TransferKind::kMessage;
  std::uint8_t priority = 24;       ///< 0 (highest) .. 31
  std::uint16_t type_id = 0;        ///< message: 16 bits; service: 8 bits; anonymous: low 2 bits on the wire
  std::uint8_t source = 0;          ///< 1..127 (0: anonymous)
  std::uint8_t destination = 0;     ///< services only, 1..127
  std::uint8_t transfer_id = 0;     ///< 0..31
  std::uint16_t discriminator = 0;  ///< anonymous messages only (14 bits)
};

/// Message frame ID: priority[28:24] | type[23:8] | 0[7] | source[6:0].
[[nodiscard]] constexpr std::uint32_t messageFrameId(std::uint8_t priority, std::uint16_t type_id,
                                                     std::uint8_t source) noexcept {
  return (std::uint32_t{priority} & 0x1Fu) << 24 | std::uint32_t{type_id} << 8 |
         (std::uint32_t{source} & 0x7Fu);
}
/// Service frame ID: priority | service type[23:16] | request[15] | destination[14:8] | 1[7] | source.
[[nodiscard]] constexpr std::uint32_t serviceFrameId(std::uint8_t priority, std::uint8_t service_type,
                                                     bool request, std::uint8_t destination,
                                                     std::uint8_t source) noexcept {
  return (std::uint32_t{priority} & 0x1Fu) << 24 | std::uint32_t{service_type} << 16 |
         (request ? 1u : 0u) << 15 | (std::uint32_t{destination} & 0x7Fu) << 8 | 1u << 7 |
         (std::uint32_t{source} & 0x7Fu);
}
/// Anonymous message frame ID: priority | discriminator[23:10] | type low bits[9:8] | 0 | source 0.
[[nodiscard]] constexpr std::uint32_t anonymousFrameId(std::uint8_t priority, std::uint16_t discriminator,
                                                       std::uint16_t type_id) noexcept {
  return (std::uint32_t{priority} & 0x1Fu) << 24 | (std::uint32_t{discriminator} & 0x3FFFu) << 10 |
         (std::uint32_t{type_id} & 0x3u) << 8;
}
/// The fields of a 29-bit DroneCAN identifier (transfer_id is left 0: it is in the tail).
[[nodiscard]] TransferMeta parseFrameId(std::uint32_t id) noexcept;
/// The identifier for `meta` (inverse of parseFrameId).
[[nodiscard]] std::uint32_t frameIdFor(const TransferMeta& meta) noexcept;

/// Tail byte: start[7] | end[6] | toggle[5] | transfer id[4:0].
[[nodiscard]] constexpr std::uint8_t tailByte(bool start, bool end, bool toggle,
                                              std::uint8_t transfer_id) noexcept {
  return static_cast<std::uint8_t>((start ? 0x80u : 0u) | (end ? 0x40u : 0u) | (toggle ? 0x20u : 0u) |
                                   (transfer_id & kTransferIdMask));
}
struct Tail {
  bool start = false;
  bool end = false;
  bool toggle = false;
  std::uint8_t transfer_id = 0;
};
[[nodiscard]] constexpr Tail parseTail(std::uint8_t b) noexcept {
  return {(b & 0x80u) != 0, (b & 0x40u) != 0, (b & 0x20u) != 0,
          static_cast<std::uint8_t>(b & kTransferIdMask)};
}

/// Writes DSDL v0 fields into a byte buffer, bit order as libcanard (fields MSB-first,
/// multi-byte values little-endian). Overflow sets !ok() and writes nothing more.
class BitWriter {
 public:
  BitWriter(std::uint8_t* buffer, std::size_t capacity_bytes) noexcept;
  /// Appends the low `bits` bits (1..64) of `value`.
  void put(std::uint64_t value, unsigned bits) noexcept;
  [[nodiscard]] bool ok() const noexcept { return ok_; }
  [[nodiscard]] std::size_t bitCount() const noexcept { return bit_; }
  [[nodiscard]] std::size_t byteCount() const noexcept { return (bit_ + 7) / 8; }

 private:
  std::uint8_t* buf_;
  std::size_t cap_bits_;
  std::size_t bit_ = 0;
  bool ok_ = true;
};

/// Reads DSDL v0 fields (inverse of BitWriter). Reading past the end sets !ok() and
/// returns 0, never reads out of bounds.
class BitReader {
 public:
  BitReader(const std::uint8_t* data, std::size_t size_bytes) noexcept
      : data_(data), size_bits_(size_bytes * 8) {}
  [[nodiscard]] std::uint64_t get(unsigned bits) noexcept;
  [[nodiscard]] std::int64_t getSigned(unsigned bits) noexcept;
  [[nodiscard]] bool ok() const noexcept { return ok_; }
  [[nodiscard]] std::size_t bitsLeft() const noexcept { return size_bits_ - bit_; }

 private:
  const std::uint8_t* data_;
  std::size_t size_bits_;
  std::size_t bit_ = 0;
  bool ok_ = true;
};

/// Frames needed for a payload of `size` bytes on classic CAN (single frame up to 7 bytes,
/// else 2 CRC bytes plus the payload in 7-byte pieces).
[[nodiscard]] constexpr std::size_t framesForPayload(std::size_t size) noexcept {
  return size <= kClassicPayloadPerFrame ? 1
                                         : (size + 2 + kClassicPayloadPerFrame - 1) / kClassicPayloadPerFrame;
}

/// Splits one transfer into classic CAN frames. Returns the number of frames written, or 0
/// when `max_frames` is too small or the transfer is impossible (anonymous multi-frame,
/// ids out of range). O(size), allocation-free.
[[nodiscard]] std::size_t encodeTransfer(const TransferMeta& meta, std::uint64_t signature,
                                         const std::uint8_t* payload, std::size_t size, CanFrame* frames,
                                         std::size_t max_frames) noexcept;

/// A data type the reassembler accepts. Frames of any other type are ignored (counted).
struct TypeEntry {
  bool service = false;  ///< true: service (request and response), false: message
  std::uint16_t type_id = 0;
  std::uint64_t signature = 0;
  std::uint16_t max_payload = 0;  ///< longer transfers are dropped (counted)
};

/// Every reason a frame is not part of a delivered transfer, counted.
struct RxStats {
  std::uint64_t frames = 0;        ///< frames offered
  std::uint64_t transfers = 0;     ///< transfers delivered
  std::uint64_t multi_frame = 0;   ///< of those, multi-frame
  std::uint64_t not_extended = 0;  ///< 11-bit, remote or error frames
  std::uint64_t empty = 0;         ///< no tail byte
  std::uint64_t malformed = 0;  ///< frame shape impossible (short non-last frame, start with toggle 1, ...)
  std::uint64_t anonymous_multi = 0;    ///< anonymous frames that are not single-frame
  std::uint64_t unknown_type = 0;       ///< data type not in the table
  std::uint64_t not_for_us = 0;         ///< service transfer addressed to another node
  std::uint64_t own_source = 0;         ///< a frame claiming our own node id (node-id conflict)
  std::uint64_t missed_start = 0;       ///< continuation frame without its start
  std::uint64_t wrong_transfer_id = 0;  ///< continuation frame of another transfer
  std::uint64_t wrong_toggle = 0;       ///< duplicated or reordered continuation frame
  std::uint64_t duplicate = 0;          ///< a transfer (start frame) seen already
  std::uint64_t out_of_order = 0;       ///< a transfer id older than the last delivered one
  std::uint64_t resync = 0;             ///< sessions re-synchronised after repeated out-of-order ids
  std::uint64_t crc_mismatch = 0;       ///< multi-frame transfer with a bad CRC
  std::uint64_t too_long = 0;           ///< payload over the type's maximum
  std::uint64_t no_session = 0;         ///< all session slots busy
  std::uint64_t timed_out = 0;          ///< transfers abandoned mid-way for the session timeout
  std::uint64_t incomplete = 0;         ///< transfers abandoned because a new one started

  [[nodiscard]] std::uint64_t dropped() const noexcept {
    return not_extended + empty + malformed + anonymous_multi + unknown_type + not_for_us + own_source +
           missed_start + wrong_transfer_id + wrong_toggle + duplicate + out_of_order + crc_mismatch +
           too_long + no_session;
  }
};

/// One delivered transfer. `payload` points into the reassembler and stays valid until the
/// next call to Reassembler::accept().
struct Transfer {
  TransferMeta meta;
  const std::uint8_t* payload = nullptr;
  std::size_t size = 0;
  TimePoint stamp{};  ///< time stamp of the first frame
};

/// Rebuilds transfers from frames. Fixed memory: kMaxSessions sessions of kMaxPayload
/// bytes each, inline. A session is (kind, type, source, destination); it times out after
/// `timeout` (2 s, CAN.md) without frames. Duplicate and out-of-order transfers and frames
/// are dropped and counted (RxStats).
class Reassembler {
 public:
  static constexpr std::size_t kMaxSessions = 24;
  static constexpr std::size_t kMaxPayload = 384;
  static constexpr std::size_t kMaxTypes = 16;
  /// Consecutive out-of-order start frames after which a session is re-synchronised (a
  /// peer that restarted, or a long outage), so a session never locks out for 2 s.
  static constexpr std::uint8_t kResyncAfter = 4;

  enum class Outcome : std::uint8_t { kComplete, kPending, kDropped };

  /// `local_node`: our node id (service transfers to others are dropped); 0 makes a
  /// passive monitor that accepts every destination (snbv_candump). `types`: the
  /// accepted data types (at most kMaxTypes are kept).
  Reassembler(std::uint8_t local_node, const TypeEntry* types, std::size_t type_count,
              Duration timeout = std::chrono::seconds(2)) noexcept;

  /// Offers one received frame (its `stamp` is the time). kComplete fills `out`.
  /// O(frame length + sessions), allocation-free, never reads outside the frame.
  [[nodiscard]] Outcome accept(const CanFrame& frame, Transfer& out) noexcept;

  [[nodiscard]] const RxStats& stats() const noexcept { return stats_; }
  [[nodiscard]] std::size_t activeSessions() const noexcept;

 private:
  struct Session {
    bool used = false;
    TransferKind kind = TransferKind::kMessage;
    std::uint16_t type_id = 0;
    std::uint8_t source = 0;
    std::uint8_t destination = 0;
    TimePoint last{};
    TimePoint start_stamp{};
    bool active = false;  ///< mid-transfer
    bool next_toggle = false;
    std::uint8_t transfer_id = 0;  ///< of the active transfer
    bool has_completed = false;
    std::uint8_t last_completed = 0;
    std::uint8_t out_of_order_streak = 0;
    std::uint8_t priority = 0;
    std::uint16_t size = 0;
    std::uint16_t crc = 0;  ///< CRC received in the first frame
    std::uint16_t max_payload = 0;
    std::uint64_t signature = 0;
    std::array<std::uint8_t, kMaxPayload> buf{};
  };

  const TypeEntry* findType(bool service, std::uint16_t type_id) const noexcept;
  Session* findSession(const TransferMeta& m, TimePoint now, bool create) noexcept;

  std::uint8_t local_node_;
  Duration timeout_;
  std::array<TypeEntry, kMaxTypes> types_{};
  std::size_t type_count_ = 0;
  std::array<Session, kMaxSessions> sessions_{};
  std::array<std::uint8_t, kClassicPayloadPerFrame> single_{};
  RxStats stats_{};
};

/// Transfer-id counters for a sender: one per (kind, type, destination), fixed memory.
class TransferIdCounter {
 public:
  /// The transfer id to use next for this stream, then advances it (mod 32).
  [[nodiscard]] std::uint8_t next(TransferKind kind, std::uint16_t type_id,
                                  std::uint8_t destination) noexcept;

 private:
  struct Slot {
    bool used = false;
    TransferKind kind = TransferKind::kMessage;
    std::uint16_t type_id = 0;
    std::uint8_t destination = 0;
    std::uint8_t next = 0;
  };
  std::array<Slot, 16> slots_{};
};

}  // namespace snbv::dronecan
