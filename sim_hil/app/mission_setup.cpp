#include "mission_setup.hpp"

#include <cstdio>
#include <utility>

#include "snbv/config/loader.hpp"
#include "snbv/msgs/coco.hpp"
#include "snbv/onboard_config/onboard_config.hpp"
#include "snbv/service/budget.hpp"
#include "snbv/sim_hil/mission_runner.hpp"

namespace {

constexpr int kExitBadConfig = 2;
constexpr int kExitUsage = 64;  // EX_USAGE

}  // namespace

int loadMissionSetup(const std::string& mission_path, const MissionOverrides& overrides, bool planner_file,
                     MissionSetup* out) {
  auto mission = snbv::config::loadFile(mission_path, snbv::sim::missionSchema());
  if (!mission) {
    std::fprintf(stderr, "snbv_sil: invalid mission: %s\n", mission.error().message().c_str());
    return kExitBadConfig;
  }
  snbv::sim::MissionConfig& m = mission.value();
  std::string text;
  if (!overrides.planner.empty()) text += "planner: " + overrides.planner + "\n";
  if (!overrides.seed.empty()) text += "seed: " + overrides.seed + "\n";
  if (!overrides.duration.empty()) text += "duration_s: " + overrides.duration + "\n";
  if (!text.empty()) {
    auto r = snbv::config::loadTextInto(text, "command line", snbv::sim::missionSchema(), &m);
    if (!r) {
      std::fprintf(stderr, "snbv_sil: invalid override: %s\n", r.error().message().c_str());
      return kExitUsage;
    }
  }

  const std::filesystem::path mission_dir = std::filesystem::path(mission_path).parent_path();
  const std::filesystem::path onboard_path = (mission_dir / m.onboard_config).lexically_normal();
  const std::filesystem::path planner_path = (onboard_path.parent_path() / "planner" /
                                              (std::string(snbv::sim::plannerFileName(m.planner)) + ".yaml"))
                                                 .lexically_normal();
  auto onboard = snbv::loadOnboardConfig(onboard_path.string(), planner_file ? planner_path.string() : "");
  if (!onboard) {
    std::fprintf(stderr, "snbv_sil: invalid onboard configuration: %s\n", onboard.error().message().c_str());
    return kExitBadConfig;
  }

  const std::string scenes_dir = (mission_dir / ".." / "scenes").lexically_normal().string();
  const std::filesystem::path scene_path = snbv::sim::scenePath(scenes_dir, m.scene);
  auto scene = snbv::sim::loadScene(scene_path.string());
  if (!scene) {
    std::fprintf(stderr, "snbv_sil: invalid scene: %s\n", scene.error().c_str());
    return kExitBadConfig;
  }
  std::string targets;
  for (const auto& t : m.targets) targets += (targets.empty() ? "" : " -> ") + t;
  std::string scene_targets;
  for (const auto c : scene.value().target_classes) {
    scene_targets += (scene_targets.empty() ? "" : " -> ") + std::string(snbv::className(c));
  }
  if (scene_targets != targets) {
    std::fprintf(stderr,
                 "snbv_sil: invalid mission: targets '%s' differ from the scene's targets '%s' (%s)\n",
                 targets.c_str(), scene_targets.c_str(), scene_path.c_str());
    return kExitBadConfig;
  }

  snbv::sim::applyPlanner(m.planner, &onboard.value());  // what runMission flies, so the set-up shows it
  // The run gives the planner the scene's flight volume: the memory it sizes is checked
  // with that volume, as the service checks its own at load.
  snbv::OnboardConfig flown = onboard.value();
  flown.planning.bounds = snbv::sim::flightBounds(scene.value(), flown.planning.rrt.vehicle_radius_m);
  if (auto checked = snbv::checkOnboardConfig(
          flown, onboard_path.string() + " with the flight volume of " + scene_path.string());
      !checked) {
    std::fprintf(stderr, "snbv_sil: invalid onboard configuration: %s\n", checked.error().message().c_str());
    return kExitBadConfig;
  }
  out->mission = std::move(m);
  out->onboard = std::move(onboard.value());
  out->scene = std::move(scene.value());
  out->onboard_path = onboard_path;
  out->scene_path = scene_path;
  out->scenes_dir = scenes_dir;
  out->targets = std::move(targets);
  return 0;
}
