// libFuzzer target: arbitrary frame sequences into the DroneCAN reassembler (as a node and
// as a passive monitor) and every completed transfer into every codec.
#include <cstddef>
#include <cstdint>
#include <cstring>

#include "decode_any.hpp"
#include "snbv/firmware_bridge/dronecan.hpp"
#include "snbv/firmware_bridge/dronecan_types.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace snbv;
  using namespace snbv::dronecan;
  std::size_t n = 0;
  const TypeEntry* types = linkTypes(n);
  Reassembler node(10, types, n);
  Reassembler monitor(0, types, n);
  TimePoint now{};
  std::size_t pos = 0;
  while (pos + 6 <= size) {
    CanFrame f;
    std::uint32_t id = 0;
    std::memcpy(&id, data + pos, 4);
    f.id = id & kCanExtIdMask;
    const std::uint8_t meta = data[pos + 4];
    f.flags = static_cast<std::uint8_t>((meta & 0x80u) != 0 ? 0 : CanFrame::kExtended);
    f.len = static_cast<std::uint8_t>(meta & 0x0Fu);  // up to 15: impossible lengths too
    now += std::chrono::milliseconds(data[pos + 5] * 10);
    pos += 6;
    const std::size_t copy = std::min<std::size_t>(std::min<std::size_t>(f.len, 8), size - pos);
    std::memcpy(f.data.data(), data + pos, copy);
    pos += copy;
    f.stamp = now;
    for (Reassembler* r : {&node, &monitor}) {
      Transfer t;
      if (r->accept(f, t) != Reassembler::Outcome::kComplete) continue;
      (void)test_support::decodeAny(t);
    }
  }
  return 0;
}
