// The planner kinds behind one pipeline choose the views they chose before the pipeline
// was split into policies: on a fixed map and seed, each baseline (and S-NBV with the
// sampled yaw, yaw.choose = false) flies a sequence of plans whose goals are compared
// with the goals the single-function planner chose (data/policy_split_views.txt, written
// by that code with SNBV_WRITE_GOLDEN=1). S-NBV's part was written again when N_rays of
// eq. 6 became solid-angle weighted (a change of its gain, not of the split); the
// baselines' parts are still the single-function planner's.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

#include "snbv/planning/nbv_planner.hpp"
#include "support/map_builder.hpp"

using namespace snbv::planning;
using namespace snbv::testing;

namespace {

// A half-explored room: walls and floor observed around the start, the far half unknown,
// a person partly seen behind a chair.
std::unique_ptr<snbv::mapping::SemanticTsdfMap> halfExploredRoom() {
  auto map = snbv::testing::makeMap(0.1, 16384);
  fillBox(*map, {-40, -40, -1}, {39, 39, -1}, Fill::kOccupied);
  fillBox(*map, {-40, -40, 0}, {-40, 39, 22}, Fill::kOccupied);
  fillBox(*map, {-39, -39, 0}, {10, 30, 22}, Fill::kFree);
  fillBox(*map, {5, -10, 0}, {8, 0, 9}, Fill::kOccupied, kChair);
  fillBox(*map, {11, -4, 0}, {12, -1, 17}, Fill::kOccupied, kPerson);
  return map;
}

std::string flySequence(snbv::PlannerKind kind, bool choose_yaw) {
  snbv::PlanningConfig c;
  c.kind = kind;
  c.bounds.min_m = {-3.6, -3.6, 0.5};
  c.bounds.max_m = {3.6, 3.6, 2.0};
  c.rrt.max_nodes = 100;
  c.gain.ray_columns = 32;
  c.gain.ray_rows = 20;
  c.yaw.choose = choose_yaw;
  snbv::ManualClock clock;
  const snbv::ClassId targets[] = {kPerson};
  auto planner = NbvPlanner::create(c, snbv::CameraConfig{}, 0.1, targets, clock);
  if (!planner) return "create failed";
  auto map = halfExploredRoom();
  Viewpoint at{{-2.0, 1.0, 1.2}, 0.3};
  std::ostringstream out;
  for (int i = 0; i < 6; ++i) {
    const PlanResult& r = planner.value()->plan(*map, at, snbv::Deadline::never());
    char line[200];
    std::snprintf(line, sizeof line, "%d %d %.4f %.4f %.4f %.4f %.6g\n", static_cast<int>(r.mode),
                  r.status.isOk() ? 1 : 0, r.goal.p_W.x(), r.goal.p_W.y(), r.goal.p_W.z(), r.goal.yaw_rad,
                  r.best_gain);
    out << line;
    at = r.goal;
  }
  return out.str();
}

std::string allSequences() {
  std::string s;
  s += "rhnbv\n" + flySequence(snbv::PlannerKind::kRhNbv, false);
  s += "frontier\n" + flySequence(snbv::PlannerKind::kFrontier, false);
  s += "snbv_random_yaw\n" + flySequence(snbv::PlannerKind::kSnbv, false);
  return s;
}

}  // namespace

TEST(PolicySplit, EachKindChoosesTheViewsItChoseBeforeTheSplit) {
  const std::string path = std::string(SNBV_PLANNING_DATA_DIR) + "/policy_split_views.txt";
  const std::string now = allSequences();
  if (std::getenv("SNBV_WRITE_GOLDEN") != nullptr) {
    std::ofstream(path) << now;
    GTEST_SKIP() << "wrote " << path;
  }
  std::ifstream in(path);
  ASSERT_TRUE(in.good()) << path;
  std::stringstream golden;
  golden << in.rdbuf();
  EXPECT_EQ(now, golden.str());
}
