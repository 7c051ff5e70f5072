// The service section of config/onboard.yaml: ranges, the cross-key rules, the shipped files.
#include <gtest/gtest.h>

#include <string>

#include "snbv/config/loader.hpp"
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
  EXPECT_EQ(load("service:\n  targets: [person, chair]\n  threads:\n    control: {period_s: 0.01, budget_s: 0.002, cpu: 1, nice: -5}\n"), "");
  EXPECT_NE(load("service:\n  targets: [unicorn]\n").find("service.targets"), std::string::npos);
  EXPECT_NE(load("service:\n  threads:\n    ingest: {nice: 40}\n").find("service.threads.ingest.nice"), std::string::npos);
  EXPECT_NE(load("service:\n  threads:\n    control: {period_s: 0.01, budget_s: 0.02}\n").find("budget"), std::string::npos);
  EXPECT_NE(load("service:\n  stall_timeout_s: 0.2\n").find("stall_timeout_s"), std::string::npos);  // planning budget 0.5 s
  EXPECT_NE(load("service:\n  snapshot_file: a/b\n").find("snapshot_file"), std::string::npos);
  EXPECT_NE(load("service:\n  max_frame_age_s: 0\n").find("max_frame_age_s"), std::string::npos);
}

TEST(ServiceConfig, SnapshotPathJoinsStateDirAndFile) {
  ServiceConfig c;
  c.state_dir = "/var/lib/snbv/";
  c.snapshot_file = "map.snbvmap";
  EXPECT_EQ(snapshotPath(c), "/var/lib/snbv/map.snbvmap");
}

}  // namespace
}  // namespace snbv
