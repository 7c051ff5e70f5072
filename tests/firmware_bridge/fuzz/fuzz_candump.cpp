// libFuzzer target: arbitrary text, line by line, into the snbv_candump decoder.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "snbv/firmware_bridge/candump.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  snbv::CandumpDecoder d;
  std::string_view text(reinterpret_cast<const char*>(data), size);
  std::string out;
  std::string error;
  while (!text.empty()) {
    const std::size_t nl = text.find('\n');
    const std::string_view line = text.substr(0, nl);
    out.clear();
    (void)d.feed(line, out, error);
    if (nl == std::string_view::npos) break;
    text.remove_prefix(nl + 1);
  }
  return 0;
}
