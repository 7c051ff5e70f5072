// Short, deterministic missions through the whole onboard pipeline in lockstep: one per
// planner in the collapsed room, asserting what must hold whatever the tuning.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <ostream>
#include <sstream>

#include "snbv/config/loader.hpp"
#include "snbv/onboard_config/onboard_config.hpp"
#include "snbv/sim_hil/mission_runner.hpp"
#include "snbv/sim_hil/mission_schema.hpp"

namespace {

/// The collapsed room at reduced camera and tree sizes, compute free (deterministic).
/// With these settings and seed 1, S-NBV first detected the person at 122 s simulated and
/// entered acquisition right after (measured 2026-12). With the per-view heading choice it
/// detects at 41 s and ends the mission itself at 112 s (snbv_random_yaw: 29 s and 171 s;
/// RH-NBV detects at 41 s, frontier at 91 s), so every planner's 60 s after-detection
/// sample is checked. A 180 s mission leaves a margin for retuning and takes ~10-40 s wall
/// in the ci preset.
snbv::sim::MissionRunOptions shortMission(const char* planner, double duration_s) {
  const std::string root = SNBV_SOURCE_DIR;
  auto mission =
      snbv::config::loadFile(root + "/config/missions/collapsed_room.yaml", snbv::sim::missionSchema());
  EXPECT_TRUE(mission);
  snbv::sim::MissionRunOptions o;
  o.mission = mission.value();
  o.mission.duration_s = duration_s;
  o.mission.compute_time_scale = 0.0;  // deterministic: compute is free, no deadlines
  o.mission.noise.depth = snbv::sim::DepthNoise::kNone;
  EXPECT_TRUE(snbv::config::loadTextInto(std::string("planner: ") + planner + "\n", "test",
                                         snbv::sim::missionSchema(), &o.mission));
  auto onboard = snbv::loadOnboardConfig(
      root + "/config/sil_onboard.yaml",
      root + "/config/planner/" + snbv::sim::plannerFileName(o.mission.planner) + ".yaml");
  EXPECT_TRUE(onboard);
  o.onboard = onboard.value();
  o.onboard.perception.camera.depth_width_px = 212;
  o.onboard.perception.camera.depth_height_px = 120;
  o.onboard.planning.rrt.max_nodes = 60;
  o.onboard.planning.gain.ray_columns = 32;
  o.onboard.planning.gain.ray_rows = 20;
  o.scenes_dir = root + "/config/scenes";
  return o;
}

std::string readFile(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// A per-target time: −1 (never) or within the mission.
void expectTimes(const std::vector<double>& v, std::size_t targets, double sim_time_s, const char* name) {
  ASSERT_EQ(v.size(), targets) << name;
  for (const double t : v) {
    EXPECT_TRUE(t == -1.0 || (t >= 0.0 && t <= sim_time_s + 1e-9)) << name << " = " << t;
  }
}

void expectFractions(const std::vector<double>& v, std::size_t targets, const char* name) {
  ASSERT_EQ(v.size(), targets) << name;
  for (const double f : v) {
    EXPECT_GE(f, 0.0) << name;
    EXPECT_LE(f, 1.0) << name;
  }
}

/// Every key of summary.json (README, "summary.json") present, each value in its range.
void expectSummaryInRange(const snbv::sim::MissionSummary& s, double duration_s) {
  const std::string json = snbv::sim::toJson(s);
  for (const char* key : {"mission",
                          "planner",
                          "seed",
                          "sim_time_s",
                          "completed",
                          "targets",
                          "targets_found",
                          "time_to_detection_s",
                          "time_to_acquisition_s",
                          "time_to_termination_s",
                          "final_roi_progress",
                          "final_roi_volume",
                          "final_roi_surface_coverage",
                          "roi_surface_voxels",
                          "roi_seeable_voxels",
                          "roi_volume_60s_after_detection",
                          "roi_surface_coverage_60s_after_detection",
                          "final_roi_to_full_volume",
                          "mean_roi_to_full_volume",
                          "final_roi_to_full_surface",
                          "mean_roi_to_full_surface",
                          "directivity_mean",
                          "directivity_std",
                          "directivity_histogram",
                          "directivity_count",
                          "directivity_from_detection_mean",
                          "directivity_from_detection_std",
                          "directivity_from_detection_histogram",
                          "directivity_from_detection_count",
                          "path_directivity_mean",
                          "path_directivity_std",
                          "path_directivity_histogram",
                          "path_directivity_count",
                          "views",
                          "views_acquisition",
                          "path_length_m",
                          "plans",
                          "planning_median_s",
                          "planning_p95_s",
                          "collisions",
                          "limits_exceeded",
                          "max_speed_mps",
                          "max_acceleration_mps2",
                          "max_yaw_rate_radps"}) {
    EXPECT_NE(json.find(std::string("\"") + key + "\": "), std::string::npos) << "missing key " << key;
  }
  EXPECT_GT(s.sim_time_s, 0.0);
  EXPECT_LE(s.sim_time_s, duration_s + 1.0);
  EXPECT_EQ(s.targets, 1u);
  EXPECT_LE(s.targets_found, s.targets);
  expectTimes(s.time_to_detection_s, s.targets, s.sim_time_s, "time_to_detection_s");
  expectTimes(s.time_to_acquisition_s, s.targets, s.sim_time_s, "time_to_acquisition_s");
  expectTimes(s.time_to_termination_s, s.targets, s.sim_time_s, "time_to_termination_s");
  std::size_t detected = 0;
  for (const double t : s.time_to_detection_s) detected += t >= 0.0 ? 1u : 0u;
  EXPECT_EQ(detected, s.targets_found);
  for (std::size_t k = 0; k < s.targets; ++k) {
    if (s.time_to_termination_s[k] >= 0.0 && s.time_to_acquisition_s[k] >= 0.0) {
      EXPECT_GE(s.time_to_termination_s[k], s.time_to_acquisition_s[k]);
    }
  }
  expectFractions(s.final_roi_progress, s.targets, "final_roi_progress");
  expectFractions(s.final_roi_volume, s.targets, "final_roi_volume");
  expectFractions(s.final_roi_surface_coverage, s.targets, "final_roi_surface_coverage");
  expectFractions(s.final_roi_to_full_volume, s.targets, "final_roi_to_full_volume");
  expectFractions(s.mean_roi_to_full_volume, s.targets, "mean_roi_to_full_volume");
  expectFractions(s.final_roi_to_full_surface, s.targets, "final_roi_to_full_surface");
  expectFractions(s.mean_roi_to_full_surface, s.targets, "mean_roi_to_full_surface");
  for (std::size_t k = 0; k < s.targets; ++k) {
    EXPECT_LE(s.roi_seeable_voxels[k], s.roi_surface_voxels[k]);
    EXPECT_GT(s.roi_seeable_voxels[k], 0.0);
    for (const auto* at : {&s.roi_volume_60s_after_detection, &s.roi_surface_coverage_60s_after_detection}) {
      const double v = (*at)[k];
      EXPECT_TRUE(v == -1.0 || (v >= 0.0 && v <= 1.0)) << v;
      EXPECT_EQ(v == -1.0, s.time_to_detection_s[k] < 0.0 ||
                               (!s.completed && s.time_to_detection_s[k] + 60.0 > s.sim_time_s));
    }
  }
  for (const auto* d : {&s.directivity, &s.directivity_from_detection, &s.path_directivity}) {
    EXPECT_GE(d->mean, -1.0);
    EXPECT_LE(d->mean, 1.0);
    EXPECT_GE(d->std, 0.0);
    EXPECT_LE(d->std, 1.0);
    EXPECT_EQ(d->histogram[0] + d->histogram[1] + d->histogram[2] + d->histogram[3], d->count);
  }
  EXPECT_LE(s.directivity.count, s.views);
  EXPECT_GE(s.directivity.count + 1, s.views);  // at most a view on the target's own position has none
  EXPECT_LE(s.directivity_from_detection.count, s.directivity.count);
  EXPECT_LE(s.path_directivity.count, static_cast<std::size_t>(s.sim_time_s) + 1);
  EXPECT_LE(s.views_acquisition, s.views);
  EXPECT_LE(s.views, s.plans);
  EXPECT_GE(s.path_length_m, 0.0);
  EXPECT_GE(s.planning_median_s, 0.0);
  EXPECT_LE(s.planning_median_s, s.planning_p95_s);
  EXPECT_GE(s.max_speed_mps, 0.0);
  EXPECT_GE(s.max_acceleration_mps2, 0.0);
  EXPECT_GE(s.max_yaw_rate_radps, 0.0);
}

/// The CSV's rows as fields (header row first).
std::vector<std::vector<std::string>> csvRows(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::stringstream lines(text);
  std::string line;
  while (std::getline(lines, line)) {
    std::vector<std::string> fields;
    std::stringstream ls(line);
    std::string f;
    while (std::getline(ls, f, ',')) fields.push_back(f);
    if (!line.empty() && line.back() == ',') fields.emplace_back();
    rows.push_back(fields);
  }
  return rows;
}

std::size_t column(const std::vector<std::string>& header, const std::string& name) {
  const auto it = std::find(header.begin(), header.end(), name);
  EXPECT_NE(it, header.end()) << name;
  return static_cast<std::size_t>(it - header.begin());
}

/// The from-detection figures are exactly the views.csv rows marked after_detection (every
/// one at or after the pursued target's detection) and the timeseries rows with a path
/// directivity (every one from the detection's sample on); the 60 s sample is the
/// timeseries row 60 s after detection. Single-target missions.
void expectFromDetectionConsistent(const snbv::sim::MissionSummary& s, const std::string& ts_csv,
                                   const std::string& views_csv) {
  const double detected_s = s.time_to_detection_s.at(0);
  const auto views = csvRows(views_csv);
  const std::size_t t_col = column(views[0], "t_s"), after = column(views[0], "after_detection"),
                    dir = column(views[0], "directivity");
  std::vector<double> after_detection;
  for (std::size_t i = 1; i < views.size(); ++i) {
    const double t = std::stod(views[i][t_col]);
    // A plan within a control tick of the detection's sample may fall on either side of it.
    if (detected_s < 0.0 || std::abs(t - detected_s) > 0.05) {
      EXPECT_EQ(views[i][after] == "1", detected_s >= 0.0 && t > detected_s) << "view at " << t;
    }
    if (views[i][after] == "1" && !views[i][dir].empty()) after_detection.push_back(std::stod(views[i][dir]));
  }
  const auto from_views = snbv::sim::directivityStats(after_detection);
  EXPECT_EQ(from_views.count, s.directivity_from_detection.count);
  EXPECT_NEAR(from_views.mean, s.directivity_from_detection.mean, 1e-4);

  const auto ts = csvRows(ts_csv);
  const std::size_t tt = column(ts[0], "t_s"), path = column(ts[0], "path_directivity"),
                    volume = column(ts[0], "roi_volume_0"),
                    coverage = column(ts[0], "roi_surface_coverage_0");
  std::size_t with_path = 0;
  bool sampled_60s = false;
  for (std::size_t i = 1; i < ts.size(); ++i) {
    const double t = std::stod(ts[i][tt]);
    EXPECT_EQ(!ts[i][path].empty(), detected_s >= 0.0 && t >= detected_s) << "sample at " << t;
    with_path += ts[i][path].empty() ? 0u : 1u;
    if (!sampled_60s && detected_s >= 0.0 && t >= detected_s + 60.0) {
      sampled_60s = true;
      EXPECT_NEAR(std::stod(ts[i][volume]), s.roi_volume_60s_after_detection[0], 1e-5);
      EXPECT_NEAR(std::stod(ts[i][coverage]), s.roi_surface_coverage_60s_after_detection[0], 1e-5);
    }
  }
  EXPECT_EQ(with_path, s.path_directivity.count);
}

struct PlannerCase {
  const char* planner;
  double duration_s;
};

void PrintTo(const PlannerCase& c, std::ostream* os) {
  *os << c.planner << " for " << c.duration_s << " s";
}

class CollapsedRoom : public ::testing::TestWithParam<PlannerCase> {};

TEST_P(CollapsedRoom, FliesSafelyWithinLimitsAndReportsEveryMetricInRange) {
  const PlannerCase c = GetParam();
  auto o = shortMission(c.planner, c.duration_s);
  // The output folder is this process's own: gtest's TempDir() is shared by every run on the
  // machine, and another run writing the same folder meanwhile corrupts what this one reads.
  const std::filesystem::path out = std::filesystem::path(::testing::TempDir()) /
                                    (std::string("mission_") + c.planner + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(out);
  struct KeptOnFailure {  // removed when the test passed, left to look at when it failed
    std::filesystem::path dir;
    ~KeptOnFailure() {
      std::error_code ec;
      if (!::testing::Test::HasFailure()) std::filesystem::remove_all(dir, ec);
    }
  } cleanup{out};
  o.out_dir = out.string();
  const auto r = snbv::sim::runMission(o);
  ASSERT_TRUE(r) << r.error();
  const auto& s = r.value();
  const std::string json = snbv::sim::toJson(s);
  EXPECT_EQ(s.planner, c.planner);
  EXPECT_EQ(s.collisions, 0u) << json;
  EXPECT_FALSE(s.limits_exceeded) << json;
  EXPECT_GT(s.plans, 3u) << json;
  EXPECT_GT(s.path_length_m, 1.0) << json;  // every planner flies
  expectSummaryInRange(s, c.duration_s);

  // The files: summary.json is the same object; the CSVs have their headers and a row per
  // sample / per selected view; scene.json names the target.
  EXPECT_EQ(readFile(out / "summary.json"), json + "\n");
  const std::string ts = readFile(out / "timeseries.csv");
  EXPECT_EQ(
      ts.rfind(
          "t_s,x_m,y_m,z_m,yaw_rad,mode,target_index,observed_voxels,plans,path_directivity,"
          "roi_progress_0,roi_volume_0,roi_surface_coverage_0,roi_to_full_volume_0,roi_to_full_surface_0\n",
          0),
      0u);
  EXPECT_GE(static_cast<double>(std::count(ts.begin(), ts.end(), '\n')), s.sim_time_s);
  const std::string views = readFile(out / "views.csv");
  EXPECT_EQ(views.rfind("t_s,x_m,y_m,z_m,yaw_rad,mode,target_index,after_detection,directivity,target_voxels,"
                        "s_unknown,s_refine,s_surround\n",
                        0),
            0u);
  EXPECT_EQ(static_cast<std::size_t>(std::count(views.begin(), views.end(), '\n')), s.views + 1);
  expectFromDetectionConsistent(s, ts, views);
  const std::string scene_text = readFile(out / "scene.json");
  const nlohmann::json scene = nlohmann::json::parse(scene_text, nullptr, /*allow_exceptions=*/false);
  ASSERT_TRUE(scene.is_object()) << scene_text.substr(0, 200);
  ASSERT_FALSE(scene.at("targets").empty());
  EXPECT_EQ(scene.at("targets").at(0).at("class"), "person") << scene_text.substr(0, 200);
  const auto& objects = scene.at("objects");
  EXPECT_TRUE(std::any_of(objects.begin(), objects.end(),
                          [](const nlohmann::json& object) { return object.at("shell") == true; }));
  EXPECT_GT(std::filesystem::file_size(out / "mesh.ply"), 1000u);

  if (std::string(c.planner) == "snbv") {
    // S-NBV finds the person, enters acquisition for it and looks at it from there on.
    EXPECT_EQ(s.targets_found, 1u) << json;
    EXPECT_GE(s.time_to_acquisition_s[0], 0.0) << json;
    EXPECT_GT(s.views_acquisition, 0u) << json;
    EXPECT_GT(s.final_roi_progress[0], 0.0) << json;
    EXPECT_GT(s.path_length_m, 1.0) << json;
  }
}

// snbv_random_yaw is S-NBV with the yaw choice off (the ablation), flown end to end.
// The frontier planner once held at its start for good (one frontier cluster around the
// whole explored space, its centroid behind the vehicle); its run checks that it flies.
INSTANTIATE_TEST_SUITE_P(Planners, CollapsedRoom,
                         ::testing::Values(PlannerCase{"snbv", 180.0}, PlannerCase{"snbv_random_yaw", 180.0},
                                           PlannerCase{"rhnbv", 180.0}, PlannerCase{"frontier", 180.0}),
                         [](const ::testing::TestParamInfo<PlannerCase>& i) {
                           return std::string(i.param.planner);
                         });

// One CI mission through MAVLink over UDP (127.0.0.1) with the PX4 profile: the link
// streams a hold from contact on, the emulated PX4 (airborne in POSCTL) takes OFFBOARD once
// that stream has run above 2 Hz for a second (PX4 offboard docs), and the whole mission
// then flies in OFFBOARD without the stream ever pausing long enough for PX4's
// COM_OF_LOSS_T failsafe. 40 s simulated: a few seconds wall in the ci preset.
TEST(Mission, Px4OffboardOverUdpFliesTheMission) {
  auto o = shortMission("snbv", 40.0);
  o.onboard.link.transport = snbv::LinkTransportKind::kUdp;
  o.onboard.link.autopilot = snbv::AutopilotKind::kPx4;
  const auto r = snbv::sim::runMission(o);
  ASSERT_TRUE(r) << r.error();
  const auto& s = r.value();
  const std::string json = snbv::sim::toJson(s);
  EXPECT_EQ(s.link.transport, "udp");
  EXPECT_EQ(s.link.autopilot, "px4");
  EXPECT_GT(s.link.keepalive_setpoints_sent, 20u);  // > 1 s of the hold stream before OFFBOARD
  EXPECT_GT(s.link.setpoints_sent, 30u * 20u);      // then goals at 20 Hz for most of the mission
  EXPECT_GE(s.link.autopilot_setpoints_accepted, s.link.setpoints_sent);
  EXPECT_EQ(s.link.link_losses, 0u);
  EXPECT_EQ(s.link.control_losses, 0u);
  EXPECT_EQ(s.link.autopilot_failsafes, 0u);  // never left OFFBOARD
  EXPECT_TRUE(s.link.in_control_at_end || s.completed);
  EXPECT_EQ(s.collisions, 0u) << json;
  EXPECT_FALSE(s.limits_exceeded) << json;
  EXPECT_GT(s.plans, 3u) << json;
  EXPECT_GT(s.path_length_m, 1.0) << json;
}

TEST(Mission, SameSeedSameMission) {
  auto o = shortMission("snbv", 15.0);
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

}  // namespace
