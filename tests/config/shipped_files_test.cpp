// The shipped config files against the code defaults (one declaration per key, issue 20):
// a value that differs from its default in code must be marked `# override: <reason>` on
// its line, a marked line must override something, and the planner files hold overrides
// only. README.md "Configuration" states the convention.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "snbv/config/loader.hpp"
#include "snbv/onboard_config/onboard_config.hpp"
#include "snbv/planning/config_schema.hpp"
#include "snbv/service/config_schema.hpp"

namespace snbv {
namespace {

std::string join(const std::vector<std::string>& lines) {
  std::string out;
  for (const auto& l : lines) out += l + "\n";
  return out;
}

std::vector<std::string> plannerProblems(const std::string& path) {
  return config::overrideProblems(path, planningSchema(), PlanningConfig{}, true, {"kind"});
}

std::vector<std::string> onboardProblems(const std::string& path) {
  return config::overrideProblems(path, onboardSchema(), OnboardConfig{}, false);
}

TEST(ShippedConfigFiles, PlannerFilesHoldOnlyMarkedOverrides) {
  for (const char* name : {"snbv", "rhnbv", "frontier"}) {
    const std::string path = std::string(SNBV_SOURCE_DIR) + "/config/planner/" + name + ".yaml";
    const auto problems = plannerProblems(path);
    EXPECT_TRUE(problems.empty()) << join(problems);
  }
}

TEST(ShippedConfigFiles, OnboardFilesMarkEveryValueThatDiffersFromTheCode) {
  for (const char* name : {"onboard", "sil_onboard"}) {
    const std::string path = std::string(SNBV_SOURCE_DIR) + "/config/" + name + ".yaml";
    const auto problems = onboardProblems(path);
    EXPECT_TRUE(problems.empty()) << join(problems);
  }
}

class OverrideCheck : public ::testing::Test {
 protected:
  std::string write(const std::string& text) {
    path_ = ::testing::TempDir() + "override_check_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name() + ".yaml";
    std::ofstream(path_) << text;
    return path_;
  }
  void TearDown() override {
    if (!path_.empty()) std::remove(path_.c_str());
  }
  std::string path_;
};

TEST_F(OverrideCheck, UnmarkedValueThatDiffersIsNamedWithFileLineAndBothValues) {
  const auto problems = onboardProblems(write("mapping:\n  voxel_size_m: 0.05\n"));
  ASSERT_EQ(problems.size(), 1u) << join(problems);
  EXPECT_EQ(problems[0], path_ +
                             ":2: mapping.voxel_size_m: 0.05 differs from the code default 0.1 without "
                             "'# override: <reason>' on its line");
}

TEST_F(OverrideCheck, MarkedOverrideAndRestatedDefaultPass) {
  EXPECT_TRUE(onboardProblems(write("mapping:\n  voxel_size_m: 0.05   # override: finer map for this room\n"
                                    "  block_voxels: 8\n"))
                  .empty());
}

TEST_F(OverrideCheck, MarkWithoutReasonDoesNotCount) {
  EXPECT_EQ(onboardProblems(write("mapping:\n  voxel_size_m: 0.05   # override:\n")).size(), 1u);
}

TEST_F(OverrideCheck, StaleMarkOnADefaultIsAProblem) {
  const auto problems = onboardProblems(write("mapping:\n  voxel_size_m: 0.10   # override: was 0.05\n"));
  ASSERT_EQ(problems.size(), 1u) << join(problems);
  EXPECT_NE(problems[0].find(":2: marked '# override:' but every key on the line has its code default"),
            std::string::npos)
      << problems[0];
}

TEST_F(OverrideCheck, OneMarkCoversAFlowMapLineThatChangesAKey) {
  EXPECT_TRUE(onboardProblems(
                  write("service:\n  threads:\n    ingest: {period_s: 0.0, cpu: 0}  # override: pinned\n"))
                  .empty());
  EXPECT_EQ(onboardProblems(write("service:\n  threads:\n    ingest: {period_s: 0.0, cpu: 0}\n")).size(), 1u);
}

TEST_F(OverrideCheck, OverridesOnlyFileRefusesRestatedDefaultsButNotExemptKeys) {
  const auto problems = plannerProblems(write("kind: snbv\nrrt:\n  max_nodes: 120\n"));
  ASSERT_EQ(problems.size(), 1u) << join(problems);
  EXPECT_NE(problems[0].find(":3: rrt.max_nodes: restates the code default 120"), std::string::npos)
      << problems[0];
}

TEST_F(OverrideCheck, FileThatDoesNotLoadIsOneProblem) {
  const auto problems = plannerProblems(write("rrt:\n  max_nodes: -3\n"));
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_NE(problems[0].find("rrt.max_nodes: -3 is out of range"), std::string::npos) << problems[0];
}

}  // namespace
}  // namespace snbv
