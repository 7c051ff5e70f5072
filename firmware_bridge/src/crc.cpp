#include "snbv/firmware_bridge/crc.hpp"

namespace snbv {

std::uint16_t crc16CcittFalse(const std::uint8_t* data, std::size_t size, std::uint16_t crc) noexcept {
  for (std::size_t i = 0; i < size; ++i) {
    crc = static_cast<std::uint16_t>(crc ^ (static_cast<std::uint16_t>(data[i]) << 8));
    for (int bit = 0; bit < 8; ++bit) {
      const unsigned wide = crc;
      crc = (wide & 0x8000u) != 0 ? static_cast<std::uint16_t>((wide << 1) ^ 0x1021u)
                                  : static_cast<std::uint16_t>(wide << 1);
    }
  }
  return crc;
}

std::uint16_t dronecanTransferCrc(std::uint64_t signature, const std::uint8_t* payload,
                                  std::size_t size) noexcept {
  std::uint8_t sig[8];
  for (int i = 0; i < 8; ++i) sig[i] = static_cast<std::uint8_t>(signature >> (8 * i));
  return crc16CcittFalse(payload, size, crc16CcittFalse(sig, sizeof sig));
}

std::uint16_t crc16Mcrf4xx(const std::uint8_t* data, std::size_t size, std::uint16_t crc) noexcept {
  for (std::size_t i = 0; i < size; ++i) crc = crc16Mcrf4xxByte(data[i], crc);
  return crc;
}

}  // namespace snbv
