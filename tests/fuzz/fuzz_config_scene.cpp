// libFuzzer target: arbitrary text as a SIL scene file (sceneSchema with its rules), and
// what it accepts built into geometry (buildScene) as `snbv_sil` does after loading. Mesh
// parts point into an empty folder, so every OBJ reference is a clean refusal; OBJ parsing
// is not fuzzed here. What the loader accepts must print as YAML that loads back.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

#include "round_trip.hpp"
#include "snbv/sim_hil/scene.hpp"
#include "snbv/sim_hil/scene_schema.hpp"

namespace {

const std::string& emptyFolder() {
  static const std::string dir = [] {
    char templ[] = "/tmp/snbv_fuzz_scene_XXXXXX";
    const char* made = ::mkdtemp(templ);
    if (made == nullptr) std::abort();
    return std::string(made);
  }();
  return dir;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  snbv::fuzz::loadAndRoundTrip(text, snbv::sim::sceneSchema(), "scene.yaml");
  snbv::sim::SceneConfig config;
  if (!snbv::config::loadTextInto(text, "scene.yaml", snbv::sim::sceneSchema(), &config)) return 0;
  // Coarse tessellation: the fuzzer looks for crashes in the builder, not for detail.
  auto scene = snbv::sim::buildScene(config, emptyFolder(), snbv::sim::TessellationConfig{8, 4});
  if (!scene) (void)scene.error().size();
  return 0;
}
