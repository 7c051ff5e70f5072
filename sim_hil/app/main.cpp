// snbv_sil: software-in-the-loop runs.
//
// `snbv_sil mission` loads and validates a mission file, the onboard configuration it
// flies and the scene it names (config/scenes/<scene>.yaml, next to the missions folder),
// then flies it in lockstep through the onboard pipeline and writes the results
// (`--check` stops after the validation). A bad file stops it with one message and exit
// status 2.
// `snbv_sil render` writes PNG pictures of scenes (overview and camera frames).

#include <cstdio>
#include <filesystem>
#include <string>
#include <string_view>

#include "snbv/config/loader.hpp"
#include "snbv/service/config_schema.hpp"
#include "snbv/service/load_config.hpp"
#include "snbv/sim_hil/mission_runner.hpp"
#include "snbv/sim_hil/mission_schema.hpp"
#include "snbv/sim_hil/scene.hpp"
#include "render.hpp"

namespace {

constexpr int kExitBadConfig = 2;
constexpr int kExitUsage = 64;  // EX_USAGE

void printHelp() {
  std::printf(
      "Usage: snbv_sil mission --mission FILE [--planner snbv|rhnbv|frontier] [--seed N] [--duration S]\n"
      "                        [--out DIR] [--check]\n"
      "       snbv_sil render [--scene NAME|all] [--scenes DIR] [--out DIR] [--m-per-px M]\n"
      "       snbv_sil describe-mission\n"
      "\n"
      "Software-in-the-loop runs of the snbv onboard stack.\n"
      "\n"
      "  mission             fly a mission in lockstep SIL through the onboard pipeline and\n"
      "                      write DIR/summary.json, DIR/timeseries.csv, DIR/mesh.ply\n"
      "    --mission FILE    mission file (YAML), e.g. config/missions/collapsed_room.yaml\n"
      "    --planner NAME    override the mission's planner\n"
      "    --seed N          override the mission's seed\n"
      "    --duration S      override the mission's simulated duration [s]\n"
      "    --out DIR         results folder (default results)\n"
      "    --check           only validate the mission, its onboard config and scene\n"
      "  render              write PNG pictures of scenes: <out>/<scene>_overview.png (top down,\n"
      "                      start pose white, target ROIs red) and, from the start pose and\n"
      "                      looking at the first target, _depth.png, _labels.png, _masks.png\n"
      "    --scene NAME      a scene of --scenes, or 'all' (default)\n"
      "    --scenes DIR      scene folder (default config/scenes)\n"
      "    --out DIR         output folder (default renders)\n"
      "    --m-per-px M      overview scale (default 0.02)\n"
      "  describe-mission    print every mission key with its type, range and default\n"
      "  --help              this text\n"
      "\n"
      "Exit status: 0 success, 1 set-up failure, 2 invalid mission or configuration,\n"
      "3 the vehicle collided, 64 bad command line.\n");
}

int usage(const char* what) {
  std::fprintf(stderr, "snbv_sil: %s (try --help)\n", what);
  return kExitUsage;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) return usage("missing command");
  const std::string_view command = argv[1];
  if (command == "--help" || command == "-h" || command == "help") {
    printHelp();
    return 0;
  }
  if (command == "describe-mission") {
    const snbv::sim::MissionConfig defaults{};
    std::fputs(snbv::config::describeMarkdown(snbv::sim::missionSchema(), &defaults).c_str(), stdout);
    return 0;
  }
  if (command == "render") return renderCommand(argc, argv);
  if (command != "mission") return usage("unknown command");

  std::string mission_path;
  std::string planner;
  std::string seed;
  std::string duration;
  bool check_only = false;
  std::string out_dir = "results";
  for (int i = 2; i < argc; ++i) {
    const std::string_view arg = argv[i];
    const bool has_value = i + 1 < argc;
    if (arg == "--help" || arg == "-h") {
      printHelp();
      return 0;
    } else if (arg == "--mission" && has_value) {
      mission_path = argv[++i];
    } else if (arg == "--planner" && has_value) {
      planner = argv[++i];
    } else if (arg == "--seed" && has_value) {
      seed = argv[++i];
    } else if (arg == "--check") {
      check_only = true;
    } else if (arg == "--duration" && has_value) {
      duration = argv[++i];
    } else if (arg == "--out" && has_value) {
      out_dir = argv[++i];
    } else {
      return usage(("unknown or incomplete argument '" + std::string(arg) + "'").c_str());
    }
  }
  if (mission_path.empty()) return usage("mission needs --mission FILE");

  auto mission = snbv::config::loadFile(mission_path, snbv::sim::missionSchema());
  if (!mission) {
    std::fprintf(stderr, "snbv_sil: invalid mission: %s\n", mission.error().message().c_str());
    return kExitBadConfig;
  }
  snbv::sim::MissionConfig& m = mission.value();
  // Command-line overrides go through the same schema as the file, so they are checked
  // exactly like it.
  std::string overrides;
  if (!planner.empty()) overrides += "planner: " + planner + "\n";
  if (!seed.empty()) overrides += "seed: " + seed + "\n";
  if (!duration.empty()) overrides += "duration_s: " + duration + "\n";
  if (!overrides.empty()) {
    auto r = snbv::config::loadTextInto(overrides, "command line", snbv::sim::missionSchema(), &m);
    if (!r) {
      std::fprintf(stderr, "snbv_sil: invalid override: %s\n", r.error().message().c_str());
      return kExitUsage;
    }
  }

  const std::filesystem::path onboard_path =
      std::filesystem::path(mission_path).parent_path() / m.onboard_config;
  // The planner file of the mission's planner (config/planner/<planner>.yaml beside the
  // onboard file) first, then the onboard file's overrides.
  const std::filesystem::path planner_path =
      onboard_path.parent_path() / "planner" / (std::string(snbv::sim::toString(m.planner)) + ".yaml");
  auto onboard =
      snbv::loadOnboardConfig(onboard_path.lexically_normal().string(), planner_path.lexically_normal().string());
  if (!onboard) {
    std::fprintf(stderr, "snbv_sil: invalid onboard configuration: %s\n", onboard.error().message().c_str());
    return kExitBadConfig;
  }

  const std::filesystem::path scene_path =
      std::filesystem::path(mission_path).parent_path() / ".." / "scenes" / (m.scene + ".yaml");
  auto scene = snbv::sim::loadScene(scene_path.lexically_normal().string());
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
    std::fprintf(stderr, "snbv_sil: invalid mission: targets '%s' differ from the scene's targets '%s' (%s)\n",
                 targets.c_str(), scene_targets.c_str(), scene_path.lexically_normal().c_str());
    return kExitBadConfig;
  }
  std::printf("snbv_sil: mission '%s' valid (%s)\n\n", m.name.c_str(), mission_path.c_str());
  std::printf("%s\n", check_only ? "would run:" : "running:");
  std::printf("  scene     %s (%s: %zu objects, %zu triangles)\n", m.scene.c_str(),
              scene_path.lexically_normal().c_str(), scene.value().objects.size(), scene.value().triangles.size());
  std::printf("  targets   %s\n", targets.c_str());
  std::printf("  planner   %s\n", snbv::sim::toString(m.planner));
  std::printf("  duration  %.0f s simulated, seed %lld, compute time x%.2f\n", m.duration_s,
              static_cast<long long>(m.seed), m.compute_time_scale);
  std::printf("  onboard   %s (voxel %.3f m, RRT* <= %lld nodes)\n", onboard_path.lexically_normal().c_str(),
              onboard.value().mapping.voxel_size_m,
              static_cast<long long>(onboard.value().planning.rrt.max_nodes));
  std::printf("  results   %s/\n", out_dir.c_str());
  if (check_only) return 0;
  std::fflush(stdout);

  snbv::sim::MissionRunOptions run;
  run.mission = m;
  run.onboard = onboard.value();
  run.scenes_dir = scene_path.parent_path().lexically_normal().string();
  run.out_dir = out_dir;
  run.progress = [](const std::string& line) {
    std::printf("  %s\n", line.c_str());
    std::fflush(stdout);
  };
  const auto result = snbv::sim::runMission(run);
  if (!result) {
    std::fprintf(stderr, "snbv_sil: mission failed to start: %s\n", result.error().c_str());
    return 1;
  }
  const auto& r = result.value();
  std::printf("\nmission %s after %.0f s simulated: %zu/%zu targets found, %zu plans (median %.3f s), path %.1f m, "
              "%zu collisions%s\n",
              r.completed ? "completed" : "ended", r.sim_time_s, r.targets_found, r.targets, r.plans,
              r.planning_median_s, r.path_length_m, r.collisions, r.limits_exceeded ? ", limits exceeded" : "");
  for (std::size_t k = 0; k < r.targets; ++k) {
    std::printf("  target %zu (%s): detected at %.0f s, ROI progress %.3f, ROI-to-full %.3f\n", k + 1,
                m.targets[k].c_str(), r.time_to_detection_s[k], r.final_roi_progress[k], r.final_roi_to_full[k]);
  }
  std::printf("  directivity %.3f +- %.3f over %zu views\n", r.directivity_mean, r.directivity_std, r.views);
  std::printf("results in %s/ (summary.json, timeseries.csv, mesh.ply)\n", out_dir.c_str());
  return r.collisions == 0 ? 0 : 3;
}
