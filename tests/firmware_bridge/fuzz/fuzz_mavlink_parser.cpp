// libFuzzer target: an arbitrary byte stream, split in arbitrary chunks, into the MAVLink 2
// parser, and every frame it accepts into every message decoder.
#include <cstddef>
#include <cstdint>

#include "decode_any.hpp"
#include "snbv/firmware_bridge/mavlink.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace snbv::mavlink;
  Parser p;
  std::size_t pos = 0;
  while (pos < size) {
    const std::size_t chunk = std::min<std::size_t>(1 + data[pos] % 128, size - pos);
    p.push(data + pos, chunk);
    pos += chunk;
    Frame f;
    while (p.poll(f)) {
      (void)test_support::unpackAny(f);
    }
  }
  return 0;
}
