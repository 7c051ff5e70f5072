// libFuzzer target: arbitrary text as an onboard file (onboardSchema, with every rule the
// service checks at load: cross-key checks, the memory budget, rate relations, the state
// directory) and as a planner file (planningSchema), as loadOnboardConfig reads them.
// What the loader accepts must print (--print-config) as YAML that loads back to the
// same configuration.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string_view>

#include "round_trip.hpp"
#include "snbv/config/loader.hpp"
#include "snbv/onboard_config/onboard_config.hpp"
#include "snbv/planning/config_schema.hpp"
#include "snbv/service/budget.hpp"
#include "snbv/service/config_schema.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  (void)snbv::fuzz::loadAndRoundTrip(text, snbv::planningSchema(), "planner.yaml");
  snbv::OnboardConfig c;
  if (snbv::fuzz::loadAndRoundTrip(text, snbv::onboardSchema(), "onboard.yaml") &&
      snbv::config::loadTextInto(text, "onboard.yaml", snbv::onboardSchema(), &c)) {
    const snbv::MemoryBudget b = snbv::memoryBudget(c);
    if (!(b.total_bytes <= b.ceiling_bytes)) {
      std::fprintf(stderr, "accepted config above its memory ceiling: %.0f > %.0f bytes\n", b.total_bytes,
                   b.ceiling_bytes);
      std::abort();
    }
  }
  return 0;
}
