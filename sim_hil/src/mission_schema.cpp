#include "snbv/sim_hil/mission_schema.hpp"

#include "snbv/msgs/coco.hpp"

namespace snbv::sim {

const char* toString(PlannerKind kind) noexcept {
  switch (kind) {
    case PlannerKind::kSnbv: return "snbv";
    case PlannerKind::kSnbvRandomYaw: return "snbv_random_yaw";
    case PlannerKind::kRhNbv: return "rhnbv";
    case PlannerKind::kFrontier: return "frontier";
  }
  return "?";
}

const char* plannerFileName(PlannerKind kind) noexcept {
  return kind == PlannerKind::kSnbvRandomYaw ? toString(PlannerKind::kSnbv) : toString(kind);
}

namespace {

const config::TypedSection<NoiseConfig>& noiseSchema() {
  static const auto schema = [] {
    config::TypedSection<NoiseConfig> s("noise", "Sensor and segmentation noise");
    s.addChoice("depth", &NoiseConfig::depth,
                {{"none", DepthNoise::kNone}, {"realsense", DepthNoise::kRealSense}})
        .doc("Depth noise model: none, or RealSense-like (sigma ~ z^2, quantisation, dropouts)");
    s.addChoice("segmentation", &NoiseConfig::segmentation,
                {{"clean", SegmentationNoise::kClean}, {"realistic", SegmentationNoise::kRealistic}})
        .doc("Instance masks: ground truth, or with misses, label flips and border errors");
    return s;
  }();
  return schema;
}

std::vector<std::string> targetClasses() {
  std::vector<std::string> names;
  for (const auto name : classNames().subspan(1)) names.emplace_back(name);  // not background
  return names;
}

}  // namespace

const config::TypedSection<MissionConfig>& missionSchema() {
  static const auto schema = [] {
    config::TypedSection<MissionConfig> s("mission", "A SIL search-and-acquisition mission");
    s.add("name", &MissionConfig::name).items(1, 64).doc("Mission name, used in results");
    s.add("scene", &MissionConfig::scene).items(1, 64).doc("Scene name: config/scenes/<scene>.yaml");
    s.add("targets", &MissionConfig::targets)
        .items(1, 8)
        .oneOf(targetClasses())
        .doc("COCO classes to find and acquire, in this order");
    s.addChoice("planner", &MissionConfig::planner,
                {{"snbv", PlannerKind::kSnbv},
                 {"snbv_random_yaw", PlannerKind::kSnbvRandomYaw},
                 {"rhnbv", PlannerKind::kRhNbv},
                 {"frontier", PlannerKind::kFrontier}})
        .doc(
            "Planner flown: semantic NBV, S-NBV with a random yaw per view (the ablation of its yaw "
            "choice: planning.yaw.choose = false), RH-NBV (Bircher 2016) or frontier (Yoder & Scherer 2016)");
    s.add("duration_s", &MissionConfig::duration_s).range(1.0, 7200.0).unit("s").doc("Simulated time limit");
    s.add("seed", &MissionConfig::seed).range(0, 4294967295.0).doc("Seed of every random choice in the run");
    s.add("compute_time_scale", &MissionConfig::compute_time_scale)
        .range(0.0, 100.0)
        .doc("Planner compute time charged to simulated time (0: free, 1: as measured)");
    s.addSection("noise", &MissionConfig::noise, noiseSchema());
    s.add("onboard_config", &MissionConfig::onboard_config)
        .items(1, 255)
        .doc("Onboard configuration flown, relative to the mission file");
    return s;
  }();
  return schema;
}

}  // namespace snbv::sim
