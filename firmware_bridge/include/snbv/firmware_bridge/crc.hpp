#pragma once
/// The two 16-bit CRCs of the link. Table-free (bitwise/nibble) so they need no static
/// initialisation; both cost a few ns per byte, allocation-free, any thread.

#include <cstddef>
#include <cstdint>

namespace snbv {

/// CRC-16/CCITT-FALSE (poly 0x1021, init 0xFFFF, no reflection, no final xor), the
/// DroneCAN transfer CRC. check("123456789") = 0x29B1. Pass the previous value to chain.
[[nodiscard]] std::uint16_t crc16CcittFalse(const std::uint8_t* data, std::size_t size,
                                            std::uint16_t crc = 0xFFFF) noexcept;

/// The DroneCAN transfer CRC seeded with a data type signature (its 8 bytes little-endian,
/// then the payload).
[[nodiscard]] std::uint16_t dronecanTransferCrc(std::uint64_t signature, const std::uint8_t* payload,
                                                std::size_t size) noexcept;

/// CRC-16/MCRF4XX (X.25 style: poly 0x1021 reflected, init 0xFFFF, no final xor), the
/// MAVLink checksum. check("123456789") = 0x6F91. Pass the previous value to chain.
[[nodiscard]] std::uint16_t crc16Mcrf4xx(const std::uint8_t* data, std::size_t size,
                                         std::uint16_t crc = 0xFFFF) noexcept;

/// One byte of the MAVLink checksum (mavlink's crc_accumulate).
[[nodiscard]] constexpr std::uint16_t crc16Mcrf4xxByte(std::uint8_t byte, std::uint16_t crc) noexcept {
  std::uint8_t tmp = static_cast<std::uint8_t>(byte ^ static_cast<std::uint8_t>(crc & 0xFF));
  tmp = static_cast<std::uint8_t>(tmp ^ static_cast<std::uint8_t>(tmp << 4));
  return static_cast<std::uint16_t>((crc >> 8) ^ (tmp << 8) ^ (tmp << 3) ^ (tmp >> 4));
}

}  // namespace snbv
