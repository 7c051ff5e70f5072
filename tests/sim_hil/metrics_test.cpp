// The harness's metric pieces on hand-made cases with known answers: which ground-truth
// surface voxels a level camera in the flight volume can see at all (ROI surface coverage's
// denominator), eq. 9 and its statistics, and the ablation planner label.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "snbv/config/loader.hpp"
#include "snbv/sim_hil/bootstrap.hpp"
#include "snbv/sim_hil/ground_truth.hpp"
#include "snbv/sim_hil/mission_runner.hpp"
#include "snbv/sim_hil/mission_schema.hpp"

namespace {

using snbv::sim::GroundTruthVoxels;
using snbv::sim::VoxelTruth;

/// A 4 x 4 x 2 m room at 0.1 m: a floor (surface layer z = 0) and a solid box on it,
/// x, y in [1.5, 2.5) m, z in [0.1, 0.6) m (surface shell, interior inside).
GroundTruthVoxels roomWithBox() {
  GroundTruthVoxels g;
  g.voxel_size_m = 0.1;
  g.dims = Eigen::Vector3i(40, 40, 20);
  g.state.assign(static_cast<std::size_t>(g.dims.prod()), VoxelTruth::kFree);
  for (int y = 0; y < 40; ++y)
    for (int x = 0; x < 40; ++x) g.state[g.index(x, y, 0)] = VoxelTruth::kSurface;
  for (int z = 1; z < 6; ++z)
    for (int y = 15; y < 25; ++y)
      for (int x = 15; x < 25; ++x) {
        const bool shell = x == 15 || x == 24 || y == 15 || y == 24 || z == 1 || z == 5;
        g.state[g.index(x, y, z)] = shell ? VoxelTruth::kSurface : VoxelTruth::kInterior;
      }
  return g;
}

/// The flight volume of the room: 0.5 m from the walls, 0.8–1.9 m high.
snbv::sim::SightConfig roomSight() {
  snbv::sim::SightConfig s;
  s.flight_W = Eigen::AlignedBox3d(Eigen::Vector3d(0.5, 0.5, 0.8), Eigen::Vector3d(3.5, 3.5, 1.9));
  return s;
}

bool seeable(const GroundTruthVoxels& g, const Eigen::Vector3i& v, const snbv::sim::SightConfig& sight) {
  const std::vector<Eigen::Vector3i> one{v};
  return snbv::sim::seeableVoxels(g, one, sight).at(0);
}

TEST(SeeableVoxels, OpenFloorTopAndSidesAreSeenTheFloorUnderTheBoxAndItsInsideAreNot) {
  const GroundTruthVoxels g = roomWithBox();
  const auto sight = roomSight();
  EXPECT_TRUE(seeable(g, {5, 5, 0}, sight));     // open floor
  EXPECT_TRUE(seeable(g, {20, 20, 5}, sight));   // the box's top
  EXPECT_TRUE(seeable(g, {15, 20, 3}, sight));   // its side, seen from above at ≤ 29°
  EXPECT_FALSE(seeable(g, {20, 20, 0}, sight));  // the floor under it
  EXPECT_FALSE(seeable(g, {20, 20, 1}, sight));  // its underside
  EXPECT_FALSE(seeable(g, {20, 20, 3}, sight));  // its inside

  // One call over many voxels answers each the same.
  const std::vector<Eigen::Vector3i> many{{5, 5, 0}, {20, 20, 0}, {20, 20, 5}};
  EXPECT_EQ(snbv::sim::seeableVoxels(g, many, sight), (std::vector<bool>{true, false, true}));
}

TEST(SeeableVoxels, TheCameraRangeLimitsWhatIsSeen) {
  const GroundTruthVoxels g = roomWithBox();
  auto sight = roomSight();
  sight.max_range_m = 0.5;  // the flight volume is ≥ 0.75 m above the floor: out of reach
  EXPECT_FALSE(seeable(g, {5, 5, 0}, sight));
  EXPECT_FALSE(seeable(g, {20, 20, 5}, sight));  // the top's centre is 0.25 m below it: 0.52 m at 29°
  sight.max_range_m = 1.0;
  EXPECT_TRUE(seeable(g, {20, 20, 5}, sight));
}

TEST(SeeableVoxels, ALevelCameraDoesNotSeeStraightDown) {
  const GroundTruthVoxels g = roomWithBox();
  auto sight = roomSight();
  // The only place to fly is a thin column straight above the floor voxel (0.55, 0.55).
  sight.flight_W = Eigen::AlignedBox3d(Eigen::Vector3d(0.5, 0.5, 1.0), Eigen::Vector3d(0.6, 0.6, 1.9));
  EXPECT_FALSE(seeable(g, {5, 5, 0}, sight));  // 90° below the camera's axis: outside ±29°
  sight.vfov_deg = 180.0;                      // a camera that could look straight down
  EXPECT_TRUE(seeable(g, {5, 5, 0}, sight));
}

TEST(SeeableVoxels, ClearanceKeepsTheCameraAwayFromSurfaces) {
  const GroundTruthVoxels g = roomWithBox();
  auto sight = roomSight();
  // Fly only in a 0.1 m thin layer just above the box's top: seen without clearance, not
  // with the body's 0.15 m.
  sight.flight_W = Eigen::AlignedBox3d(Eigen::Vector3d(1.5, 1.5, 0.6), Eigen::Vector3d(2.5, 2.5, 0.7));
  EXPECT_TRUE(seeable(g, {20, 20, 5}, sight));
  sight.clearance_m = 0.15;
  EXPECT_FALSE(seeable(g, {20, 20, 5}, sight));
}

TEST(Directivity, CosineOfTheLevelCameraAxisToTheTarget) {
  const Eigen::Vector3d p(1.0, 1.0, 1.0);
  const Eigen::Vector3d target(3.0, 1.0, 1.0);
  EXPECT_NEAR(snbv::sim::directivity(p, 0.0, target), 1.0, 1e-12);                     // facing it
  EXPECT_NEAR(snbv::sim::directivity(p, std::numbers::pi, target), -1.0, 1e-12);       // behind the camera
  EXPECT_NEAR(snbv::sim::directivity(p, std::numbers::pi / 2.0, target), 0.0, 1e-12);  // beside it
  // The camera is level: a target 2 m ahead and 2 m below is at 45°.
  EXPECT_NEAR(snbv::sim::directivity(p, 0.0, Eigen::Vector3d(3.0, 1.0, -1.0)), std::sqrt(0.5), 1e-12);
  EXPECT_TRUE(std::isnan(snbv::sim::directivity(p, 0.0, p)));  // on the target
}

TEST(Directivity, StatisticsOnThePapersBinsLeaveOutNaN) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const auto d = snbv::sim::directivityStats({1.0, 0.6, -0.7, 0.2, nan, -0.2, 0.5, -0.5});
  EXPECT_EQ(d.count, 7u);
  EXPECT_EQ(d.histogram, (std::array<std::size_t, 4>{1, 2, 1, 3}));  // −0.5 → [−0.5, 0), 0.5 → [0.5, 1]
  EXPECT_NEAR(d.mean, 0.9 / 7.0, 1e-12);
  double var = 0.0;
  for (const double x : {1.0, 0.6, -0.7, 0.2, -0.2, 0.5, -0.5}) var += (x - d.mean) * (x - d.mean);
  EXPECT_NEAR(d.std, std::sqrt(var / 7.0), 1e-12);
  const auto none = snbv::sim::directivityStats({nan});
  EXPECT_EQ(none.count, 0u);
  EXPECT_EQ(none.mean, 0.0);
}

TEST(PlannerLabel, SnbvRandomYawIsSnbvWithTheYawChoiceOff) {
  snbv::sim::MissionConfig m;
  ASSERT_TRUE(
      snbv::config::loadTextInto("planner: snbv_random_yaw\n", "test", snbv::sim::missionSchema(), &m));
  EXPECT_EQ(m.planner, snbv::sim::PlannerKind::kSnbvRandomYaw);
  EXPECT_STREQ(snbv::sim::toString(m.planner), "snbv_random_yaw");
  EXPECT_STREQ(snbv::sim::plannerFileName(m.planner), "snbv");  // flies S-NBV's planner file

  snbv::OnboardConfig onboard;
  ASSERT_TRUE(onboard.planning.yaw.choose);
  snbv::sim::applyPlanner(m.planner, &onboard);
  EXPECT_EQ(onboard.planning.kind, snbv::PlannerKind::kSnbv);
  EXPECT_FALSE(onboard.planning.yaw.choose);

  // The others keep the yaw switch as configured.
  for (const auto& [kind, planning] :
       {std::pair{snbv::sim::PlannerKind::kSnbv, snbv::PlannerKind::kSnbv},
        std::pair{snbv::sim::PlannerKind::kRhNbv, snbv::PlannerKind::kRhNbv},
        std::pair{snbv::sim::PlannerKind::kFrontier, snbv::PlannerKind::kFrontier}}) {
    snbv::OnboardConfig o;
    snbv::sim::applyPlanner(kind, &o);
    EXPECT_EQ(o.planning.kind, planning) << snbv::sim::toString(kind);
    EXPECT_TRUE(o.planning.yaw.choose) << snbv::sim::toString(kind);
    EXPECT_STREQ(snbv::sim::plannerFileName(kind), snbv::sim::toString(kind));
  }
}

TEST(PlannerLabel, AnUnknownLabelIsRejected) {
  snbv::sim::MissionConfig m;
  EXPECT_FALSE(snbv::config::loadTextInto("planner: snbv_no_yaw\n", "test", snbv::sim::missionSchema(), &m));
}

}  // namespace

// Issue 16: summary.json lists every collision with its explanation (the keys
// tools/plot_mission.py marks on trajectory.png).
TEST(SummaryJson, CollisionEventsAreWrittenWithTheirExplanation) {
  snbv::sim::MissionSummary s;
  s.collisions = 1;
  snbv::sim::CollisionRecord r;
  r.t_s = 12.5;
  r.p_W = {2.3, 3.0, 1.5};
  r.v_W = {0.4, 0.0, 0.0};
  r.speed_mps = 0.4;
  r.object = "shelf_1";
  r.object_class = "refrigerator";
  r.part = 1;
  r.penetration_m = 0.004;
  r.plan = 7;
  r.plan_t_s = 2.5;
  r.segment = 1;
  r.segment_from_W = {1, 3, 1.5};
  r.segment_to_W = {5, 3, 1.5};
  s.collision_events.push_back(r);
  const nlohmann::json j = nlohmann::json::parse(snbv::sim::toJson(s));
  EXPECT_EQ(j.at("collisions"), 1);
  const nlohmann::json expected = nlohmann::json::parse(
      R"([{"t_s": 12.5, "p_W": [2.3, 3, 1.5], "v_W": [0.4, 0, 0], "speed_mps": 0.4, "object": "shelf_1",
           "object_class": "refrigerator", "part": 1, "penetration_m": 0.004, "plan": 7, "plan_t_s": 2.5,
           "segment": 1, "segment_from_W": [1, 3, 1.5], "segment_to_W": [5, 3, 1.5]}])");
  EXPECT_EQ(j.at("collision_events"), expected) << j.dump();
  s.collision_events.clear();
  s.collisions = 0;
  const nlohmann::json none = nlohmann::json::parse(snbv::sim::toJson(s));
  EXPECT_EQ(none.at("collisions"), 0);
  EXPECT_EQ(none.at("collision_events"), nlohmann::json::array());
}

// Issue 20: summary.json is JSON whatever the run gives it: a directivity without views
// (NaN) is null, not the "nan" no JSON reader takes, and names are escaped. Read back by the
// comparison's reader (null as NaN), collision events and all (its old hand-written parser
// gave up at the first object inside an array).
TEST(SummaryJson, IsValidJsonWithNanAndQuotesAndReadsBack) {
  snbv::sim::MissionSummary s;
  s.mission = "room \"7\"\\east";
  s.planner = "snbv";
  s.targets = 1;
  s.time_to_detection_s = {-1.0};
  s.final_roi_volume = {0.25};
  s.directivity.mean = std::numeric_limits<double>::quiet_NaN();
  s.collisions = 1;
  s.collision_events.emplace_back();
  s.collision_events.back().object = "tab\tle";
  const std::string text = snbv::sim::toJson(s);
  const nlohmann::json j = nlohmann::json::parse(text, nullptr, /*allow_exceptions=*/false);
  ASSERT_FALSE(j.is_discarded()) << text;
  EXPECT_EQ(j.at("mission"), "room \"7\"\\east");
  EXPECT_TRUE(j.at("directivity_mean").is_null());
  EXPECT_EQ(j.at("collision_events").at(0).at("object"), "tab\tle");

  const auto read = snbv::sim::readSummaryJson(text);
  ASSERT_TRUE(read.has_value());
  EXPECT_EQ(read->at("mission").text, "room \"7\"\\east");
  ASSERT_EQ(read->at("directivity_mean").numbers.size(), 1u);
  EXPECT_TRUE(std::isnan(read->at("directivity_mean").numbers[0]));
  EXPECT_EQ(read->at("final_roi_volume").numbers, std::vector<double>{0.25});
  EXPECT_EQ(read->at("collisions").numbers, std::vector<double>{1.0});
  EXPECT_EQ(read->at("limits_exceeded").numbers, std::vector<double>{0.0});
  EXPECT_EQ(read->at("directivity_histogram").numbers.size(), 4u);
  EXPECT_FALSE(snbv::sim::readSummaryJson("{\"mission\": ").has_value());
  EXPECT_FALSE(snbv::sim::readSummaryJson("[1, 2]").has_value());
}

// Issue 20: the vehicle model checks the flown state against the planner's limits, handed
// to it by the run's set-up (it no longer includes the planner's configuration).
TEST(DynamicsFor, ChecksTheFlownStateAgainstThePlannersLimits) {
  snbv::OnboardConfig onboard;
  onboard.planning.limits.max_velocity_mps = 1.3;
  onboard.planning.limits.max_acceleration_mps2 = 2.1;
  onboard.planning.limits.max_yaw_rate_radps = 0.4;
  const snbv::sim::DynamicsConfig dc = snbv::sim::dynamicsFor(onboard);
  EXPECT_EQ(dc.limits.max_velocity_mps, 1.3);
  EXPECT_EQ(dc.limits.max_acceleration_mps2, 2.1);
  EXPECT_EQ(dc.limits.max_yaw_rate_radps, 0.4);
  EXPECT_EQ(dc.rate_hz, snbv::sim::DynamicsConfig{}.rate_hz);
}

// The bootstrap interval of a difference of means (the comparison report's confidence).
TEST(BootstrapDifference, SeparatedSeedsExcludeZeroAndOverlappingOnesDoNot) {
  using snbv::sim::bootstrapDifference;
  // Five seeds each, far apart: every resample keeps the sign, the interval lies above 0 and
  // holds the difference of the means (40 − 20 = 20).
  const auto apart = bootstrapDifference({40, 41, 39, 42, 38}, {20, 21, 19, 22, 18});
  EXPECT_DOUBLE_EQ(apart.difference, 20.0);
  EXPECT_GT(apart.low, 15.0);
  EXPECT_LT(apart.high, 25.0);
  EXPECT_LE(apart.low, apart.difference);
  EXPECT_GE(apart.high, apart.difference);
  EXPECT_TRUE(apart.excludesZero());
  // The same means but a seed spread larger than the gap (the search-time case: one seed at
  // 11 s, another at 141 s): ahead on the mean, yet the interval spans 0.
  const auto spread = bootstrapDifference({50, 41, 32, 47, 32}, {127, 11, 141, 12, 128});
  EXPECT_LT(spread.difference, 0.0);
  EXPECT_LT(spread.low, 0.0);
  EXPECT_GT(spread.high, 0.0);
  EXPECT_FALSE(spread.excludesZero());
  // Fixed generator: the same figures give the same interval (a report made twice is the same).
  const auto again = bootstrapDifference({50, 41, 32, 47, 32}, {127, 11, 141, 12, 128});
  EXPECT_EQ(again.low, spread.low);
  EXPECT_EQ(again.high, spread.high);
  // A wider level gives a wider interval.
  const auto wide = bootstrapDifference({50, 41, 32, 47, 32}, {127, 11, 141, 12, 128}, 0.99);
  EXPECT_LE(wide.low, spread.low);
  EXPECT_GE(wide.high, spread.high);
  // One seed a side: no spread to resample, the interval is the difference itself.
  const auto single = bootstrapDifference({3.0}, {1.0});
  EXPECT_DOUBLE_EQ(single.low, 2.0);
  EXPECT_DOUBLE_EQ(single.high, 2.0);
  EXPECT_THROW(bootstrapDifference({}, {1.0}), std::invalid_argument);
  EXPECT_THROW(bootstrapDifference({1.0}, {1.0}, 1.0), std::invalid_argument);
}
