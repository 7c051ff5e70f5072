// Marching-cubes mesh + PLY export, and the map snapshot round trip and its rejections.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstddef>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <limits>
#include <string>

#include "snbv/mapping/integrator.hpp"
#include "snbv/mapping/mesh.hpp"
#include "snbv/mapping/snapshot.hpp"
#include "synthetic_scene.hpp"
#include "test_map.hpp"

namespace snbv::mapping {
namespace {

using namespace snbv::testing;

MappingConfig config(double voxel_m = 0.1) {
  return testing::mapConfig(voxel_m, 4000, 424, 240);
}

std::unique_ptr<SemanticTsdfMap> roomMap(int frames) {
  auto map = std::move(SemanticTsdfMap::create(config())).value();
  auto fast = std::move(DepthIntegrator::create(*map)).value();
  const Scene scene = furnishedRoom();
  for (const auto& T : roomPath(frames)) {
    const RenderedFrame f = render(scene, d435Intrinsics(212, 120), T);
    const DepthImage d = f.depth();
    const LabelImage l = f.labels();
    EXPECT_TRUE(fast->integrate(d, &l).isOk());
  }
  return map;
}

std::string tempPath(const char* name) {
  return ::testing::TempDir() + "snbv_" + std::to_string(::getpid()) + "_" + name;
}

std::string readAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void writeAll(const std::string& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

TEST(Mesh, WallMeshLiesOnTheWallAndCarriesItsClassColour) {
  Scene scene;
  scene.has_room = false;
  scene.boxes.push_back({{3.0, -10.0, -10.0}, {3.5, 10.0, 10.0}, 9, 61});
  auto map = std::move(SemanticTsdfMap::create(config())).value();
  auto fast = std::move(DepthIntegrator::create(*map)).value();
  const RenderedFrame f =
      render(scene, d435Intrinsics(128, 96), cameraPose({0.0, 0.0, 1.0}, 0.0), 87.0, 58.0);
  const DepthImage d = f.depth();
  const LabelImage l = f.labels();
  ASSERT_TRUE(fast->integrate(d, &l).isOk());
  const Mesh mesh = extractMesh(*map);
  ASSERT_GT(mesh.triangleCount(), 100u);
  int on_wall = 0;
  int labelled = 0;
  for (std::size_t i = 0; i < mesh.vertices_W.size(); ++i) {
    on_wall += std::abs(mesh.vertices_W[i].x() - 3.0f) < 0.05f;
    labelled += mesh.vertex_class[i] == 61;
  }
  EXPECT_GE(on_wall, static_cast<int>(0.98 * static_cast<double>(mesh.vertices_W.size())));
  EXPECT_GE(labelled, static_cast<int>(0.95 * static_cast<double>(mesh.vertices_W.size())));
  EXPECT_EQ(mesh.colours[0], classColour(mesh.vertex_class[0]));
  EXPECT_NE(classColour(61), classColour(kBackgroundClass));

  const std::string ply = tempPath("wall.ply");
  ASSERT_TRUE(writePly(mesh, ply.c_str()).isOk());
  const std::string bytes = readAll(ply);
  const std::string header_end = "end_header\n";
  const std::size_t body = bytes.find(header_end);
  ASSERT_NE(body, std::string::npos);
  EXPECT_NE(bytes.find("element vertex " + std::to_string(mesh.vertices_W.size()) + "\n"), std::string::npos);
  EXPECT_NE(bytes.find("element face " + std::to_string(mesh.triangleCount()) + "\n"), std::string::npos);
  EXPECT_EQ(bytes.size() - body - header_end.size(), mesh.vertices_W.size() * 15 + mesh.triangleCount() * 13);
  std::remove(ply.c_str());
  EXPECT_EQ(writePly(mesh, "/nonexistent-dir/x.ply").code(), StatusCode::kIoError);
}

bool sameBlocks(const SemanticTsdfMap& a, const SemanticTsdfMap& b) {
  if (a.stats().blocks_in_use != b.stats().blocks_in_use) return false;
  bool same = true;
  const std::size_t nv = static_cast<std::size_t>(a.voxelsPerBlock());
  a.forEachBlock([&](std::uint32_t s) {
    const std::uint32_t t = b.findBlock(a.header(s).index);
    if (t == kNoSlot) {
      same = false;
      return;
    }
    same = same && std::memcmp(a.tsdfBlock(s), b.tsdfBlock(t), nv * sizeof(TsdfVoxel)) == 0 &&
           std::memcmp(a.labelBlock(s), b.labelBlock(t), nv * sizeof(LabelVoxel)) == 0 &&
           a.header(s).classes == b.header(t).classes;
  });
  return same;
}

TEST(Snapshot, RoundTripIsBitIdentical) {
  auto map = roomMap(6);
  const std::string path = tempPath("map.snbv");
  ASSERT_TRUE(saveSnapshot(*map, path.c_str()).isOk());
  EXPECT_FALSE(std::ifstream(path + ".tmp." + std::to_string(::getpid())).good());  // renamed away
  auto loaded = std::move(SemanticTsdfMap::create(config())).value();
  const Status s = loadSnapshot(path.c_str(), *loaded);
  ASSERT_TRUE(s.isOk()) << s.message();
  EXPECT_TRUE(sameBlocks(*map, *loaded));
  EXPECT_EQ(map->countStates().occupied, loaded->countStates().occupied);
  // Saving the loaded map gives the same bytes (block order may differ only if slots
  // differ; a fresh map fills slots in file order, so the files match).
  const std::string again = tempPath("again.snbv");
  ASSERT_TRUE(saveSnapshot(*loaded, again.c_str()).isOk());
  EXPECT_EQ(readAll(path), readAll(again));
  std::remove(path.c_str());
  std::remove(again.c_str());
}

TEST(Snapshot, CorruptTruncatedOrForeignFilesAreRejectedAndTheMapIsUntouched) {
  auto map = roomMap(3);
  const std::string path = tempPath("good.snbv");
  ASSERT_TRUE(saveSnapshot(*map, path.c_str()).isOk());
  const std::string good = readAll(path);
  auto target = roomMap(2);
  const std::size_t blocks_before = target->stats().blocks_in_use;
  const std::string bad = tempPath("bad.snbv");
  const auto tryLoad = [&](const std::string& bytes) {
    writeAll(bad, bytes);
    return loadSnapshot(bad.c_str(), *target).code();
  };
  std::string flipped = good;
  flipped[good.size() / 2] = static_cast<char>(flipped[good.size() / 2] ^ 0x40);
  EXPECT_EQ(tryLoad(flipped), StatusCode::kCorrupt);
  EXPECT_EQ(tryLoad(good.substr(0, good.size() - 1)), StatusCode::kCorrupt);
  EXPECT_EQ(tryLoad(good.substr(0, 100)), StatusCode::kCorrupt);
  EXPECT_EQ(tryLoad(good.substr(0, 10)), StatusCode::kCorrupt);
  EXPECT_EQ(tryLoad(""), StatusCode::kCorrupt);
  EXPECT_EQ(tryLoad("not a snapshot at all, just some text that is long enough to fill a header ......"),
            StatusCode::kCorrupt);
  std::string other_version = good;
  other_version[8] = 9;
  EXPECT_EQ(tryLoad(other_version), StatusCode::kInvalidArgument);
  EXPECT_EQ(loadSnapshot(tempPath("missing.snbv").c_str(), *target).code(), StatusCode::kNotFound);
  EXPECT_EQ(target->stats().blocks_in_use, blocks_before);
  // Another voxel size is refused, so is a pool too small for the file.
  auto fine = std::move(SemanticTsdfMap::create(config(0.05))).value();
  EXPECT_EQ(loadSnapshot(path.c_str(), *fine).code(), StatusCode::kInvalidArgument);
  MappingConfig tiny = config();
  tiny.pool_blocks = 16;
  auto small = std::move(SemanticTsdfMap::create(tiny)).value();
  EXPECT_EQ(loadSnapshot(path.c_str(), *small).code(), StatusCode::kResourceExhausted);
  std::remove(path.c_str());
  std::remove(bad.c_str());
}

/// `bytes` (a snapshot) with its trailing FNV-1a 64 checksum recomputed, as a writer
/// that wrote garbage would have made it.
std::string withChecksum(std::string bytes) {
  std::uint64_t h = 1469598103934665603ull;
  for (std::size_t i = 0; i + 8 < bytes.size(); ++i) {
    h = (h ^ static_cast<unsigned char>(bytes[i])) * 1099511628211ull;
  }
  std::memcpy(bytes.data() + bytes.size() - 8, &h, sizeof h);
  return bytes;
}

// Issue 16: a file with a valid checksum but contents that mean nothing is not flown on.
TEST(Snapshot, MeaningIsCheckedNotOnlyTheChecksum) {
  auto map = roomMap(3);
  const std::string path = tempPath("meaning.snbv");
  ASSERT_TRUE(saveSnapshot(*map, path.c_str()).isOk());
  const std::string good = readAll(path);
  auto target = roomMap(2);
  const std::size_t blocks_before = target->stats().blocks_in_use;
  const std::string bad = tempPath("meaning_bad.snbv");
  const auto tryLoad = [&](const std::string& bytes) {
    writeAll(bad, withChecksum(bytes));
    return loadSnapshot(bad.c_str(), *target);
  };
  ASSERT_TRUE(tryLoad(good).isOk());  // the checksum helper is the writer's
  ASSERT_TRUE(loadSnapshot(path.c_str(), *target).isOk());
  const std::size_t loaded_blocks = target->stats().blocks_in_use;
  constexpr std::size_t kHeader = 64, kBlockHeader = 32;
  const std::size_t nv = 8 * 8 * 8;
  const std::size_t tsdf0 = kHeader + kBlockHeader;            // first block's first TsdfVoxel
  const std::size_t labels0 = tsdf0 + nv * sizeof(TsdfVoxel);  // its first LabelVoxel
  const auto patched = [&](std::size_t at, const void* value, std::size_t n) {
    std::string b = good;
    std::memcpy(b.data() + at, value, n);
    return b;
  };
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  const float far = 5.0f;  // 50 voxels: outside the 0.3 m truncation band
  const float negative = -1.0f;
  const Status s_nan = tryLoad(patched(tsdf0, &nan, 4));
  EXPECT_EQ(s_nan.code(), StatusCode::kCorrupt);
  EXPECT_NE(s_nan.message().find("non-finite"), std::string_view::npos) << s_nan.message();
  EXPECT_EQ(tryLoad(patched(tsdf0 + 4, &inf, 4)).code(), StatusCode::kCorrupt);       // weight inf
  EXPECT_EQ(tryLoad(patched(tsdf0 + 4, &negative, 4)).code(), StatusCode::kCorrupt);  // weight < 0
  EXPECT_EQ(tryLoad(patched(tsdf0, &far, 4)).code(), StatusCode::kCorrupt);
  const std::uint8_t class255 = 255;
  const Status s_class = tryLoad(patched(labels0 + offsetof(LabelVoxel, class_id), &class255, 1));
  EXPECT_EQ(s_class.code(), StatusCode::kCorrupt);
  EXPECT_NE(s_class.message().find("unknown class"), std::string_view::npos) << s_class.message();
  const std::uint64_t garbage_mask = ~std::uint64_t{0};
  EXPECT_EQ(tryLoad(patched(kHeader + 24, &garbage_mask, 8)).code(), StatusCode::kCorrupt);  // classes[1]
  // Another truncation distance (header offset 48) is another map's.
  const double tau = 0.5;
  EXPECT_EQ(tryLoad(patched(48, &tau, 8)).code(), StatusCode::kInvalidArgument);
  // Every refusal left the map as it was.
  EXPECT_EQ(target->stats().blocks_in_use, loaded_blocks);
  EXPECT_GT(blocks_before, 0u);
  std::remove(path.c_str());
  std::remove(bad.c_str());
}

}  // namespace
}  // namespace snbv::mapping
