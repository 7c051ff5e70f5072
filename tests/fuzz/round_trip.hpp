#pragma once
// Shared by the config fuzz targets: load `text` with `schema`; when it is accepted, the
// effective configuration as `--print-config` prints it (dumpYaml) must load again and
// print the same. A failure aborts, which libFuzzer reports with the input.
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

#include "snbv/config/loader.hpp"

namespace snbv::fuzz {

template <typename T>
bool loadAndRoundTrip(std::string_view text, const config::TypedSection<T>& schema, const char* name) {
  T loaded{};
  auto r = config::loadTextInto(text, name, schema, &loaded);
  if (!r) {
    (void)r.error().message();
    return false;
  }
  const std::string printed = config::dumpYaml(schema, &loaded);
  T again{};
  auto back = config::loadTextInto(printed, "printed", schema, &again);
  if (!back) {
    std::fprintf(stderr, "accepted %s does not load back from its print: %s\n%s\n", name,
                 back.error().message().c_str(), printed.c_str());
    std::abort();
  }
  if (config::dumpYaml(schema, &again) != printed) {
    std::fprintf(stderr, "accepted %s prints differently after a round trip:\n%s\n", name, printed.c_str());
    std::abort();
  }
  return true;
}

}  // namespace snbv::fuzz
