// snbv_sil: software-in-the-loop runs.
//
// `snbv_sil mission` loads and validates a mission file, the onboard configuration it
// flies and the scene it names (config/scenes/<scene>.yaml, next to the missions folder),
// then flies it in lockstep through the onboard pipeline and writes the results
// (`--check` stops after the validation). A bad file stops it with one message and exit
// status 2.
// `snbv_sil render` writes PNG pictures of scenes (overview and camera frames).

#include <cstdint>
#include <cstdio>
#include <optional>
#include <string>
#include <string_view>

#include "compare.hpp"
#include "mission_setup.hpp"
#include "plots.hpp"
#include "render.hpp"
#include "snbv/config/loader.hpp"
#include "snbv/sim_hil/mission_runner.hpp"
#include "snbv/sim_hil/mission_schema.hpp"
#include "snbv/version/cli.hpp"
#include "snbv/version/version.hpp"
#include "world.hpp"

namespace {

constexpr int kExitBadConfig = 2;

void printHelp() {
  std::printf(
      "Usage: snbv_sil mission --mission FILE [--planner snbv|snbv_random_yaw|rhnbv|frontier] [--seed N]\n"
      "                        [--duration S] [--out DIR] [--check] [--no-plots]\n"
      "       snbv_sil render [--scene NAME|all] [--scenes DIR] [--out DIR] [--m-per-px M]\n"
      "       snbv_sil world --mission FILE [--seed N] [--duration S] [--out DIR] [--dds-domain N]\n"
      "                      [--topic-prefix P] [--camera-rate HZ] [--wait-onboard S]\n"
      "                      [--depth-encoding 16UC1|32FC1] [--stamp-offset S] [--stamp-jitter S]\n"
      "                      [--autopilot-clock-offset S] [--autopilot-drift-ppm PPM]\n"
      "       snbv_sil compare [--missions a,b,c] [--planners ...] [--seeds N] [--jobs J] [--out DIR] (see "
      "compare --help)\n"
      "       snbv_sil describe-mission\n"
      "\n"
      "Software-in-the-loop runs of the snbv onboard stack.\n"
      "\n"
      "  mission             fly a mission in lockstep SIL through the onboard pipeline and\n"
      "                      write DIR/summary.json, DIR/timeseries.csv, DIR/views.csv,\n"
      "                      DIR/scene.json, DIR/mesh.ply and the plots DIR/*.png\n"
      "    --mission FILE    mission file (YAML), e.g. config/missions/collapsed_room.yaml\n"
      "    --planner NAME    override the mission's planner (snbv_random_yaw: S-NBV with\n"
      "                      planning.yaw.choose off, the yaw-choice ablation)\n"
      "    --seed N          override the mission's seed\n"
      "    --duration S      override the mission's simulated duration [s]\n"
      "    --out DIR         results folder (default results)\n"
      "    --check           only validate the mission, its onboard config and scene\n"
      "    --no-plots        do not run tools/plot_mission.py at the end\n"
      "  render              write PNG pictures of scenes: <out>/<scene>_overview.png (top down,\n"
      "                      start pose white, target ROIs red) and, from the start pose and\n"
      "                      looking at the first target, _depth.png, _labels.png, _masks.png\n"
      "    --scene NAME      a scene of --scenes, or 'all' (default)\n"
      "    --scenes DIR      scene folder (default config/scenes)\n"
      "    --out DIR         output folder (default renders)\n"
      "    --m-per-px M      overview scale (default 0.02)\n"
      "  world               the SIL world as its own process, in real time, for snbv_onboard:\n"
      "                      camera frames out over DDS as a RealSense driver would (system-time\n"
      "                      stamps, no pose), the emulated autopilot (its own clock) on the emulated\n"
      "                      CAN bus (hub at the onboard config's link.emulated_bus); writes\n"
      "                      DIR/summary.json; exit 5 if a target was not found\n"
      "  describe-mission    print every mission key with its type, range and default\n"
      "  --help              this text\n"
      "  --version           version and git revision\n"
      "\n"
      "Exit status: 0 success, 1 set-up failure, 2 invalid mission or configuration,\n"
      "3 the vehicle collided, 64 bad command line.\n");
}

int usage(const char* what) {
  return snbv::cli::usage("snbv_sil", what);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) return usage("missing command");
  const std::string_view command = argv[1];
  if (command == "--help" || command == "-h" || command == "help") {
    printHelp();
    return 0;
  }
  if (command == "--version") {
    snbv::printVersion("snbv_sil");
    return 0;
  }
  if (command == "describe-mission") {
    const snbv::sim::MissionConfig defaults{};
    std::fputs(snbv::config::describeMarkdown(snbv::sim::missionSchema(), &defaults).c_str(), stdout);
    return 0;
  }
  if (command == "render") return renderCommand(argc, argv);
  if (command == "world") return worldCommand(argc, argv);
  if (command == "compare") return compareCommand(argc, argv);
  if (command != "mission") return usage("unknown command");

  std::string mission_path;
  std::string planner;
  std::optional<std::int64_t> seed;
  std::string duration;
  bool check_only = false;
  bool no_plots = false;
  std::string out_dir = "results";
  CLI::App app{"fly a mission in lockstep SIL", "snbv_sil mission"};
  app.add_option("--mission", mission_path);
  app.add_option("--planner", planner);  // its choices are the mission schema's (checked below)
  app.add_option("--seed", seed);
  app.add_option("--duration", duration)->check(snbv::cli::finiteIn(0.0, 1e9, "s"));
  app.add_option("--out", out_dir);
  app.add_flag("--check", check_only);
  app.add_flag("--no-plots", no_plots);
  if (const auto status = snbv::cli::parse(app, argc - 1, argv + 1, printHelp)) return *status;
  const bool plots = !no_plots;
  if (mission_path.empty()) return usage("mission needs --mission FILE");

  MissionSetup setup;
  if (const int status =
          loadMissionSetup(mission_path, {planner, seed ? std::to_string(*seed) : std::string(), duration},
                           /*planner_file=*/true, &setup);
      status != 0) {
    return status;
  }
  const snbv::sim::MissionConfig& m = setup.mission;
  const std::string& targets = setup.targets;
  std::printf("snbv_sil: mission '%s' valid (%s)\n\n", m.name.c_str(), mission_path.c_str());
  std::printf("%s\n", check_only ? "would run:" : "running:");
  std::printf("  scene     %s (%s: %zu objects, %zu triangles)\n", m.scene.c_str(), setup.scene_path.c_str(),
              setup.scene.objects.size(), setup.scene.triangles.size());
  std::printf("  targets   %s\n", targets.c_str());
  // The baselines keep their own papers' view yaw; only S-NBV has the switch.
  const char* yaw = setup.onboard.planning.kind != snbv::PlannerKind::kSnbv ? ""
                    : setup.onboard.planning.yaw.choose                     ? " (yaw choice on)"
                                                                            : " (yaw choice off)";
  std::printf("  planner   %s%s\n", snbv::sim::toString(m.planner), yaw);
  std::printf("  duration  %.0f s simulated, seed %lld, compute time x%.2f\n", m.duration_s,
              static_cast<long long>(m.seed), m.compute_time_scale);
  std::printf("  onboard   %s (voxel %.3f m, RRT* <= %lld nodes)\n", setup.onboard_path.c_str(),
              setup.onboard.mapping.voxel_size_m,
              static_cast<long long>(setup.onboard.planning.rrt.max_nodes));
  // The flight volume the lockstep run gives the planner; an onboard flown against this
  // mission's world in another process needs the same (its planning.bounds).
  const snbv::BoundsConfig fb =
      snbv::sim::flightBounds(setup.scene, setup.onboard.planning.rrt.vehicle_radius_m);
  std::printf("  flight    planning.bounds min_m [%.3f, %.3f, %.3f] max_m [%.3f, %.3f, %.3f]\n", fb.min_m[0],
              fb.min_m[1], fb.min_m[2], fb.max_m[0], fb.max_m[1], fb.max_m[2]);
  std::printf("  results   %s/\n", out_dir.c_str());
  if (check_only) return 0;
  std::fflush(stdout);

  snbv::sim::MissionRunOptions run;
  run.mission = m;
  run.onboard = setup.onboard;
  run.scenes_dir = setup.scenes_dir;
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
  std::printf(
      "\nmission %s after %.0f s simulated: %zu/%zu targets found, %zu plans (median %.3f s), path %.1f m, "
      "%zu collisions%s\n",
      r.completed ? "completed" : "ended", r.sim_time_s, r.targets_found, r.targets, r.plans,
      r.planning_median_s, r.path_length_m, r.collisions, r.limits_exceeded ? ", limits exceeded" : "");
  for (std::size_t k = 0; k < r.targets; ++k) {
    std::printf(
        "  target %zu (%s): detected at %.0f s, ROI progress %.3f, normalised ROI volume %.3f, ROI surface "
        "coverage %.3f, ROI-to-full %.3f (volume) %.3f (surfaces)\n",
        k + 1, m.targets[k].c_str(), r.time_to_detection_s[k], r.final_roi_progress[k], r.final_roi_volume[k],
        r.final_roi_surface_coverage[k], r.final_roi_to_full_volume[k], r.final_roi_to_full_surface[k]);
  }
  std::printf(
      "  directivity %.3f +- %.3f over %zu views; from first detection %.3f +- %.3f over %zu views, "
      "along the path %.3f over %zu s\n",
      r.directivity.mean, r.directivity.std, r.views, r.directivity_from_detection.mean,
      r.directivity_from_detection.std, r.directivity_from_detection.count, r.path_directivity.mean,
      r.path_directivity.count);
  std::printf("results in %s/ (summary.json, timeseries.csv, views.csv, scene.json, mesh.ply)\n",
              out_dir.c_str());
  std::fflush(stdout);
  if (plots && runPlotScript("plot_mission.py", {out_dir}, out_dir + "/plots.log")) {
    std::printf("plots in %s/: mission.png (all in one), roi.png, directivity.png, trajectory.png\n",
                out_dir.c_str());
  }
  return r.collisions == 0 ? 0 : 3;
}
