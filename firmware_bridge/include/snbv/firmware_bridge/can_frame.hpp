#pragma once
/// One CAN frame as the codecs see it, independent of the transport (no kernel headers).
///
/// `id` is the bare 11- or 29-bit identifier; the kind of frame is in `flags`. The
/// transports convert to and from the kernel's `struct can_frame` (16 bytes) and
/// `struct canfd_frame` (72 bytes) byte layouts, which the emulated bus carries verbatim.

#include <array>
#include <cstddef>
#include <cstdint>

#include "snbv/common/clock.hpp"

namespace snbv {

inline constexpr std::size_t kCanClassicMaxLen = 8;
inline constexpr std::size_t kCanFdMaxLen = 64;
inline constexpr std::uint32_t kCanExtIdMask = 0x1FFFFFFFu;

struct CanFrame {
  enum Flags : std::uint8_t {
    kExtended = 1u << 0,  ///< 29-bit identifier (DroneCAN uses only these)
    kFd = 1u << 1,        ///< CAN FD frame (up to 64 data bytes)
    kBrs = 1u << 2,       ///< CAN FD bit-rate switch
    kRemote = 1u << 3,    ///< remote transmission request (never used by DroneCAN)
    kError = 1u << 4,     ///< error frame reported by the controller
  };
  std::uint32_t id = 0;  ///< identifier without flag bits
  std::uint8_t len = 0;  ///< data bytes used (<= 8 classic, <= 64 FD)
  std::uint8_t flags = kExtended;
  std::array<std::uint8_t, kCanFdMaxLen> data{};
  TimePoint stamp{};  ///< reception time (SO_TIMESTAMPNS or the injected clock)

  [[nodiscard]] constexpr bool extended() const noexcept { return (flags & kExtended) != 0; }
  [[nodiscard]] constexpr bool fd() const noexcept { return (flags & kFd) != 0; }
};

/// A receive filter, SocketCAN semantics: a frame passes when
/// `(frame_key & mask) == (id & mask)`, where frame_key is the id with bit 31 set for
/// extended frames (CAN_EFF_FLAG) and bit 30 for remote frames (CAN_RTR_FLAG).
struct CanFilter {
  static constexpr std::uint32_t kEffFlag = 0x80000000u;
  static constexpr std::uint32_t kRtrFlag = 0x40000000u;
  std::uint32_t id = 0;
  std::uint32_t mask = 0;
};

/// The SocketCAN-style key of a frame used by filters (id | EFF | RTR bits).
[[nodiscard]] constexpr std::uint32_t filterKey(const CanFrame& f) noexcept {
  return f.id | (f.extended() ? CanFilter::kEffFlag : 0u) |
         ((f.flags & CanFrame::kRemote) != 0 ? CanFilter::kRtrFlag : 0u);
}

/// True when `f` passes at least one filter; an empty filter list passes everything.
[[nodiscard]] bool passesFilters(const CanFrame& f, const CanFilter* filters, std::size_t count) noexcept;

/// The kernel's frame layouts, byte for byte (host byte order, as the kernel uses):
///   can_frame   (16): u32 can_id | u8 len | u8 pad | u8 res0 | u8 len8_dlc | u8 data[8]
///   canfd_frame (72): u32 can_id | u8 len | u8 flags | u8 res0 | u8 res1 | u8 data[64]
/// can_id carries CAN_EFF_FLAG (bit 31), CAN_RTR_FLAG (30), CAN_ERR_FLAG (29).
inline constexpr std::size_t kWireClassicSize = 16;
inline constexpr std::size_t kWireFdSize = 72;

/// Writes `f` in the kernel layout; returns the bytes written (16, or 72 for FD frames).
/// `out` must hold 72 bytes.
std::size_t toWire(const CanFrame& f, std::uint8_t* out) noexcept;
/// Reads a 16- or 72-byte kernel frame; false (and `out` untouched) for any other size
/// or an impossible length field.
[[nodiscard]] bool fromWire(const std::uint8_t* in, std::size_t size, CanFrame& out) noexcept;

}  // namespace snbv
