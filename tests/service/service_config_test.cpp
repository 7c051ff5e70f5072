// The service section of config/onboard.yaml: ranges, the cross-key rules, the shipped files.
#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "snbv/config/loader.hpp"
#include "snbv/onboard_config/onboard_config.hpp"
#include "snbv/service/budget.hpp"
#include "snbv/service/config_schema.hpp"
#include "snbv/service/service.hpp"

namespace snbv {
namespace {

std::string load(const std::string& text) {
  auto r = config::loadText(text, "test.yaml", onboardSchema());
  return r ? std::string() : std::string(r.error().message());
}

TEST(ServiceConfig, ShippedFilesAreValid) {
  for (const char* f : {"/config/onboard.yaml", "/config/sil_onboard.yaml"}) {
    auto r = config::loadFile(std::string(SNBV_SOURCE_DIR) + f, onboardSchema());
    EXPECT_TRUE(r) << f << ": " << (r ? "" : std::string(r.error().message()));
  }
}

TEST(ServiceConfig, RangesAndRulesAreEnforcedWithTheKeyNamed) {
  EXPECT_EQ(load("service:\n  targets: [person, chair]\n  threads:\n    control: {period_s: 0.01, budget_s: "
                 "0.002, cpu: 1, nice: -5}\n"),
            "");
  EXPECT_NE(load("service:\n  targets: [unicorn]\n").find("service.targets"), std::string::npos);
  EXPECT_NE(load("service:\n  threads:\n    ingest: {nice: 40}\n").find("service.threads.ingest.nice"),
            std::string::npos);
  EXPECT_NE(load("service:\n  threads:\n    control: {period_s: 0.01, budget_s: 0.02}\n").find("budget"),
            std::string::npos);
  EXPECT_NE(load("service:\n  stall_timeout_s: 0.2\n").find("stall_timeout_s"),
            std::string::npos);  // planning budget 0.5 s
  EXPECT_NE(load("service:\n  snapshot_file: a/b\n").find("snapshot_file"), std::string::npos);
  EXPECT_NE(load("service:\n  max_frame_age_s: 0\n").find("max_frame_age_s"), std::string::npos);
}

TEST(ServiceConfig, SnapshotPathJoinsStateDirAndFile) {
  ServiceConfig c;
  c.state_dir = "/var/lib/snbv/";
  c.snapshot_file = "map.snbvmap";
  EXPECT_EQ(snapshotPath(c), "/var/lib/snbv/map.snbvmap");
}

// ---- What --check accepts, runs (issue 16): derived sizes, rates and paths at load. ----

/// The error of `text` as the loader reports it (empty when valid).
std::string problemOf(const std::string& text) {
  return load(text);
}

TEST(ServiceBudget, MemoryAboveTheCeilingIsRefusedNamingTheLargestPart) {
  // std::bad_alloc at start before: 4 Mi blocks of 8^3 voxels are 33 GB.
  const std::string pool = problemOf("mapping:\n  pool_blocks: 4194304\n");
  EXPECT_NE(pool.find("test.yaml:2: mapping.pool_blocks: needs"), std::string::npos) << pool;
  EXPECT_NE(pool.find("above service.memory_max_mib 1536 MiB"), std::string::npos) << pool;
  // A 9.2 GB PlanningVolume before: flight bounds of +-1000 m.
  const std::string bounds =
      problemOf("planning:\n  bounds:\n    min_m: [-1000, -1000, -1000]\n    max_m: [1000, 1000, 1000]\n");
  EXPECT_NE(bounds.find("test.yaml:3: planning.bounds: needs"), std::string::npos) << bounds;
  // The same pool fits a higher ceiling; a lower ceiling refuses the shipped sizes.
  EXPECT_EQ(problemOf("mapping:\n  pool_blocks: 131072\nservice:\n  memory_max_mib: 4096\n"), "");
  EXPECT_NE(problemOf("service:\n  memory_max_mib: 256\n").find("needs"), std::string::npos);
}

TEST(ServiceBudget, BudgetCountsWhatTheMapAllocates) {
  OnboardConfig c;
  c.mapping.pool_blocks = 1000;
  c.mapping.block_voxels = 8;
  const MemoryBudget b = memoryBudget(c);
  // 16 B per voxel in both layers, plus headers and hash: within 2 % of the voxels alone.
  EXPECT_GE(b.map_pool_bytes, 1000.0 * 512 * 16);
  EXPECT_LE(b.map_pool_bytes, 1000.0 * 512 * 16 * 1.02);
  EXPECT_GT(b.planning_grid_bytes, 0.0);
  EXPECT_NEAR(b.ceiling_bytes, 1536.0 * 1024 * 1024, 1.0);
}

TEST(ServiceBudget, DepthFramesLargerThanTheMapTakesAreRefused) {
  // 4096^2 frames with max_image 1280x800: every frame refused by the map (and 2 GB RSS).
  const std::string e = problemOf("perception:\n  camera: {depth_width_px: 4096, depth_height_px: 4096}\n");
  EXPECT_NE(e.find("test.yaml:2: perception.camera.depth_width_px:"), std::string::npos) << e;
  EXPECT_NE(e.find("exceed mapping.max_image_width_px"), std::string::npos) << e;
}

TEST(ServiceBudget, ControlPeriodAboveTheSetpointPeriodIsRefused) {
  const std::string slow =
      problemOf("service:\n  stall_timeout_s: 10\n  threads:\n    control: {period_s: 5, budget_s: 0.002}\n");
  EXPECT_NE(
      slow.find("test.yaml:4: service.threads.control.period_s: the control period 5 s is longer than the "
                "setpoint period 0.05 s"),
      std::string::npos)
      << slow;
  const std::string rate =
      problemOf("link:\n  setpoint_rate_hz: 100\n");  // control at 50 Hz, setpoints at 100
  EXPECT_NE(rate.find("service.threads.control.period_s"), std::string::npos) << rate;
  EXPECT_EQ(problemOf("link:\n  setpoint_rate_hz: 50\n"), "");
  const std::string timeout = problemOf(
      "link:\n  autopilot_timeout_s: 0.1\n  setpoint_rate_hz: 5\n"
      "service:\n  threads:\n    control: {period_s: 0.2, budget_s: 0.002}\n");
  EXPECT_NE(timeout.find("test.yaml:2: link.autopilot_timeout_s:"), std::string::npos) << timeout;
}

TEST(ServiceBudget, StateDirectoryMustBeUsableAtLoad) {
  const std::string file = ::testing::TempDir() + "/budget_state_file";
  std::ofstream(file) << "x";
  const std::string not_dir = problemOf("service:\n  state_dir: " + file + "\n");
  EXPECT_NE(not_dir.find("test.yaml:2: service.state_dir: " + file + " is not a directory"),
            std::string::npos)
      << not_dir;
  const std::string below_file = problemOf("service:\n  state_dir: " + file + "/state\n");
  EXPECT_NE(below_file.find("service.state_dir"), std::string::npos) << below_file;
  // Missing, under a writable parent: made at start, so valid.
  EXPECT_EQ(problemOf("service:\n  state_dir: " + ::testing::TempDir() + "/budget_new/state\n"), "");
  EXPECT_EQ(stateDirProblem(::testing::TempDir()), "");
}

TEST(ServiceBudget, CheckRunsTheRulesOnAChangedConfig) {
  OnboardConfig c;
  c.service.state_dir = ::testing::TempDir();
  EXPECT_TRUE(checkOnboardConfig(c, "defaults"));
  c.planning.bounds.min_m = {-500.0, -500.0, -10.0};  // the SIL sets the volume from its scene
  c.planning.bounds.max_m = {500.0, 500.0, 10.0};
  auto r = checkOnboardConfig(c, "defaults");
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().key, "planning.bounds");
}

TEST(ServiceBudget, DefaultCeilingIsTheUnitsMemoryMax) {
  std::ifstream unit(std::string(SNBV_SOURCE_DIR) + "/systemd/snbv-onboard.service");
  const std::string text((std::istreambuf_iterator<char>(unit)), {});
  // The line "MemoryMax=<n>M" (a plain search: std::regex trips GCC 12's
  // -Wmaybe-uninitialized in the sanitizer builds).
  const std::string key = "\nMemoryMax=";
  const std::size_t at = text.find(key);
  ASSERT_NE(at, std::string::npos) << "MemoryMax=<n>M in the unit";
  const std::size_t begin = at + key.size();
  const std::size_t end = text.find_first_not_of("0123456789", begin);
  ASSERT_TRUE(end != std::string::npos && end > begin && text.compare(end, 2, "M\n") == 0)
      << "MemoryMax=<n>M in the unit";
  EXPECT_EQ(ServiceConfig{}.memory_max_mib, std::stoi(text.substr(begin, end - begin)));
}

}  // namespace
}  // namespace snbv
