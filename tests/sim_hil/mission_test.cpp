// A short, deterministic mission through the whole onboard pipeline in lockstep.
#include "snbv/sim_hil/mission_runner.hpp"

#include <gtest/gtest.h>

#include "snbv/config/loader.hpp"
#include "snbv/service/load_config.hpp"
#include "snbv/sim_hil/mission_schema.hpp"

namespace {

snbv::sim::MissionRunOptions shortMission(const char* planner) {
  const std::string root = SNBV_SOURCE_DIR;
  auto mission = snbv::config::loadFile(root + "/config/missions/collapsed_room.yaml", snbv::sim::missionSchema());
  auto onboard = snbv::loadOnboardConfig(root + "/config/sil_onboard.yaml",
                                         root + "/config/planner/" + std::string(planner) + ".yaml");
  EXPECT_TRUE(mission && onboard);
  snbv::sim::MissionRunOptions o;
  o.mission = mission.value();
  o.mission.duration_s = 40.0;
  o.mission.compute_time_scale = 0.0;  // deterministic: compute is free, no deadlines
  o.mission.noise.depth = snbv::sim::DepthNoise::kNone;
  (void)snbv::config::loadTextInto(std::string("planner: ") + planner + "\n", "test", snbv::sim::missionSchema(), &o.mission);
  o.onboard = onboard.value();
  o.onboard.perception.camera.depth_width_px = 212;
  o.onboard.perception.camera.depth_height_px = 120;
  o.onboard.planning.rrt.max_nodes = 60;
  o.onboard.planning.gain.ray_columns = 32;
  o.onboard.planning.gain.ray_rows = 20;
  o.scenes_dir = root + "/config/scenes";
  return o;
}

}  // namespace

TEST(Mission, SnbvFliesSafelyAndMapsTheRoom) {
  const auto r = snbv::sim::runMission(shortMission("snbv"));
  ASSERT_TRUE(r) << r.error();
  const auto& s = r.value();
  EXPECT_GT(s.plans, 3u);
  EXPECT_GT(s.path_length_m, 1.0);
  EXPECT_EQ(s.collisions, 0u);
  EXPECT_FALSE(s.limits_exceeded) << snbv::sim::toJson(s);
  EXPECT_GE(s.sim_time_s, 10.0);
  ASSERT_EQ(s.final_roi_progress.size(), 1u);
  EXPECT_GE(s.final_roi_progress[0], 0.0);
}

TEST(Mission, SameSeedSameMission) {
  auto o = shortMission("snbv");
  o.mission.duration_s = 15.0;
  const auto a = snbv::sim::runMission(o);
  const auto b = snbv::sim::runMission(o);
  ASSERT_TRUE(a && b);
  // Everything but the measured compute times is identical.
  auto sa = a.value();
  auto sb = b.value();
  sa.planning_median_s = sa.planning_p95_s = sb.planning_median_s = sb.planning_p95_s = 0.0;
  EXPECT_EQ(snbv::sim::toJson(sa), snbv::sim::toJson(sb));
  EXPECT_GT(sa.plans, 2u);
}
