// libFuzzer target: arbitrary text as a SIL mission file (missionSchema). What the loader
// accepts must print as YAML that loads back to the same mission.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "round_trip.hpp"
#include "snbv/sim_hil/mission_schema.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  snbv::fuzz::loadAndRoundTrip(std::string_view(reinterpret_cast<const char*>(data), size),
                               snbv::sim::missionSchema(), "mission.yaml");
  return 0;
}
