#include "snbv/firmware_bridge/can_frame.hpp"

#include <algorithm>
#include <cstring>

namespace snbv {
namespace {
constexpr std::uint32_t kWireEff = 0x80000000u;
constexpr std::uint32_t kWireRtr = 0x40000000u;
constexpr std::uint32_t kWireErr = 0x20000000u;
constexpr std::uint8_t kWireFdBrs = 0x01;
}  // namespace

bool passesFilters(const CanFrame& f, const CanFilter* filters, std::size_t count) noexcept {
  if (count == 0) return true;
  const std::uint32_t key = filterKey(f);
  for (std::size_t i = 0; i < count; ++i) {
    if ((key & filters[i].mask) == (filters[i].id & filters[i].mask)) return true;
  }
  return false;
}

std::size_t toWire(const CanFrame& f, std::uint8_t* out) noexcept {
  std::uint32_t can_id = f.id & (f.extended() ? kCanExtIdMask : 0x7FFu);
  if (f.extended()) can_id |= kWireEff;
  if ((f.flags & CanFrame::kRemote) != 0) can_id |= kWireRtr;
  if ((f.flags & CanFrame::kError) != 0) can_id |= kWireErr;
  const std::size_t size = f.fd() ? kWireFdSize : kWireClassicSize;
  const std::size_t max_len = f.fd() ? kCanFdMaxLen : kCanClassicMaxLen;
  const std::uint8_t len = static_cast<std::uint8_t>(std::min<std::size_t>(f.len, max_len));
  std::memset(out, 0, size);
  std::memcpy(out, &can_id, 4);  // host byte order, as the kernel
  out[4] = len;
  if (f.fd()) out[5] = (f.flags & CanFrame::kBrs) != 0 ? kWireFdBrs : 0;
  std::memcpy(out + 8, f.data.data(), len);
  return size;
}

bool fromWire(const std::uint8_t* in, std::size_t size, CanFrame& out) noexcept {
  if (size != kWireClassicSize && size != kWireFdSize) return false;
  const bool fd = size == kWireFdSize;
  std::uint32_t can_id = 0;
  std::memcpy(&can_id, in, 4);
  const std::uint8_t len = in[4];
  if (len > (fd ? kCanFdMaxLen : kCanClassicMaxLen)) return false;
  CanFrame f;
  f.flags = 0;
  if ((can_id & kWireEff) != 0) f.flags |= CanFrame::kExtended;
  if ((can_id & kWireRtr) != 0) f.flags |= CanFrame::kRemote;
  if ((can_id & kWireErr) != 0) f.flags |= CanFrame::kError;
  if (fd) {
    f.flags |= CanFrame::kFd;
    if ((in[5] & kWireFdBrs) != 0) f.flags |= CanFrame::kBrs;
  }
  f.id = can_id & ((can_id & kWireEff) != 0 ? kCanExtIdMask : 0x7FFu);
  if ((can_id & kWireErr) != 0) f.id = can_id & kCanExtIdMask;  // error class bits
  f.len = len;
  std::memcpy(f.data.data(), in + 8, len);
  f.stamp = out.stamp;
  out = f;
  return true;
}

}  // namespace snbv
