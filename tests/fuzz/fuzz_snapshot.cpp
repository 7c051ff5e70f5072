// libFuzzer target: arbitrary bytes as a map snapshot file (mapping::loadSnapshot), with
// a map configured as the service's (8³ blocks, 0.1 m voxels, 3-voxel truncation) and a
// small pool. The first input byte chooses how the rest is written: bit 0 set appends the
// right FNV-1a 64 trailer, so the fuzzer gets past the checksum to the checks of meaning;
// clear writes the bytes as they are. A snapshot that loads must mesh, count and save,
// and what it saves must load again.
#include <sys/stat.h>
#include <unistd.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>

#include "snbv/mapping/map.hpp"
#include "snbv/mapping/mesh.hpp"
#include "snbv/mapping/snapshot.hpp"

namespace {

struct Fixture {
  std::string dir;
  std::string input;   // the fuzzed file
  std::string output;  // what a loaded map saves
  std::unique_ptr<snbv::mapping::SemanticTsdfMap> map;
  std::unique_ptr<snbv::mapping::SemanticTsdfMap> reloaded;
};

Fixture& fixture() {
  static Fixture f = [] {
    Fixture x;
    char templ[] = "/dev/shm/snbv_fuzz_snapshot_XXXXXX";
    if (::mkdtemp(templ) == nullptr) std::abort();
    x.dir = templ;
    x.input = x.dir + "/in.snbvmap";
    x.output = x.dir + "/out.snbvmap";
    snbv::MappingConfig c;
    c.pool_blocks = 16;
    auto m = snbv::mapping::SemanticTsdfMap::create(c);
    auto r = snbv::mapping::SemanticTsdfMap::create(c);
    if (!m || !r) std::abort();
    x.map = std::move(m).value();
    x.reloaded = std::move(r).value();
    return x;
  }();
  return f;
}

std::uint64_t fnv1a64(const std::uint8_t* data, std::size_t size) {
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (std::size_t i = 0; i < size; ++i) {
    h ^= data[i];
    h *= 0x100000001b3ull;
  }
  return h;
}

bool writeFile(const std::string& path, const std::uint8_t* data, std::size_t size, bool add_checksum) {
  std::FILE* out = std::fopen(path.c_str(), "wb");
  if (out == nullptr) return false;
  bool ok = std::fwrite(data, 1, size, out) == size;
  if (add_checksum) {
    const std::uint64_t sum = fnv1a64(data, size);
    ok = ok && std::fwrite(&sum, sizeof sum, 1, out) == 1;
  }
  return std::fclose(out) == 0 && ok;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  Fixture& f = fixture();
  if (!writeFile(f.input, data + 1, size - 1, (data[0] & 1u) != 0)) std::abort();
  const snbv::Status loaded = snbv::mapping::loadSnapshot(f.input.c_str(), *f.map);
  if (!loaded) return 0;
  const snbv::mapping::Mesh mesh = snbv::mapping::extractMesh(*f.map);
  for (const auto& v : mesh.vertices_W) {
    if (!v.allFinite()) {
      std::fprintf(stderr, "a loaded snapshot meshes to a vertex that is not finite\n");
      std::abort();
    }
  }
  (void)f.map->countStates();
  const snbv::Status saved = snbv::mapping::saveSnapshot(*f.map, f.output.c_str());
  const snbv::Status again = snbv::mapping::loadSnapshot(f.output.c_str(), *f.reloaded);
  if (!saved || !again) {
    std::fprintf(stderr, "a loaded snapshot does not save and load again: %.*s / %.*s\n",
                 static_cast<int>(saved.message().size()), saved.message().data(),
                 static_cast<int>(again.message().size()), again.message().data());
    std::abort();
  }
  return 0;
}
