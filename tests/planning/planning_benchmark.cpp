// Planning-time benchmark (issue: ≤ 100 ms median, ≤ 200 ms p95, ≥ 100 evaluated views):
// one full planning iteration — snapshot of the map, L_tgt and its distance field, free
// space, the tree, the gains of every node, selection, the trajectory — on recorded
// mid-mission maps of the shipped SIL missions, on one core. Prints median and p95 of
// each part. Not a test: run it by hand.
//
//   build/ci/tests/planning/planning_benchmark [--plans N] [--at S] [--record] [mission ...]
//
// Maps: each mission (default: the three paper settings) is flown in lockstep SIL with
// S-NBV until S simulated seconds after it first entered acquisition (default 20: the
// target has been seen and is being acquired; at most the mission's duration), and the
// onboard map and pose at that instant are saved beside this binary (where the target is
// not found within the mission's duration, the map at its end)
// (planning_maps/<mission>_acq<S>s.snbvmap + .pose); later runs reuse them (--record
// flies them again). The planner configuration is the shipped one (config/planner/snbv.yaml,
// then config/sil_onboard.yaml).
//
// One planner per map plans N times from the recorded pose; the first plan, which also
// builds L_tgt and its distance field d (in flight: again only when L_tgt has grown
// enough), is printed apart from the others' median and p95. Times are CPU time of the
// planning thread (what one core spends; robust when other work shares the machine),
// and wall time beside it.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "snbv/common/clock.hpp"
#include "snbv/mapping/map.hpp"
#include "snbv/mapping/snapshot.hpp"
#include "snbv/msgs/coco.hpp"
#include "snbv/onboard_config/onboard_config.hpp"
#include "snbv/planning/nbv_planner.hpp"
#include "snbv/sim_hil/mission_runner.hpp"
#include "snbv/sim_hil/mission_schema.hpp"
#include "snbv/sim_hil/scene.hpp"
#include "snbv/version/cli.hpp"

namespace {

// The planner's clock here: CPU time of the calling thread.
class ThreadCpuClock final : public snbv::Clock {
 public:
  snbv::TimePoint now() const noexcept override {
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return snbv::TimePoint(std::chrono::seconds(ts.tv_sec) + std::chrono::nanoseconds(ts.tv_nsec));
  }
  bool waitUntil(snbv::TimePoint) noexcept override { return false; }
  void cancelWaits() noexcept override {}
  void resetCancel() noexcept override {}
};

struct Series {
  std::vector<double> v;
  void add(double x) { v.push_back(x); }
  double q(double p) {
    std::sort(v.begin(), v.end());
    return v.empty() ? 0.0
                     : v[std::min(v.size() - 1,
                                  static_cast<std::size_t>(p * static_cast<double>(v.size() - 1) + 0.5))];
  }
};

struct Recorded {
  snbv::planning::Viewpoint pose;
  double t_s = 0.0;  ///< simulated time of the recording
};

std::string source(const std::string& rel) {
  return std::string(SNBV_SOURCE_DIR) + "/" + rel;
}

}  // namespace

int main(int argc, char** argv) {
  int plans = 21;
  double at_s = 20.0;
  bool record = false;
  std::vector<std::string> missions;
  CLI::App app{"planning benchmark: recorded maps, timed plans", "planning_benchmark"};
  app.add_option("--plans", plans)->check(CLI::Range(1, 100000));
  app.add_option("--at", at_s, "record the map this long after acquisition began [s]")
      ->check(snbv::cli::finiteIn(0.0, 1e6, "s"));
  app.add_flag("--record", record);
  app.add_option("missions", missions, "mission names (default: all three)");
  if (const auto status = snbv::cli::parse(app, argc, argv)) return *status;
  if (missions.empty()) missions = {"collapsed_room", "kitchen_dining", "kitchen_dining_multi"};
  const std::filesystem::path map_dir = std::filesystem::path(SNBV_BENCH_MAP_DIR);
  std::filesystem::create_directories(map_dir);

  Series all_total;
  std::size_t min_views = SIZE_MAX;
  for (const std::string& name : missions) {
    auto mission =
        snbv::config::loadFile(source("config/missions/" + name + ".yaml"), snbv::sim::missionSchema());
    if (!mission) {
      std::fprintf(stderr, "%s\n", mission.error().message().c_str());
      return 1;
    }
    auto onboard =
        snbv::loadOnboardConfig(source("config/sil_onboard.yaml"), source("config/planner/snbv.yaml"));
    if (!onboard) {
      std::fprintf(stderr, "%s\n", onboard.error().message().c_str());
      return 1;
    }
    auto scene = snbv::sim::loadScene(source("config/scenes/" + mission.value().scene + ".yaml"));
    if (!scene) {
      std::fprintf(stderr, "%s\n", scene.error().c_str());
      return 1;
    }
    char stem[256];
    std::snprintf(stem, sizeof stem, "%s_acq%.0fs", name.c_str(), at_s);
    const std::filesystem::path map_path = map_dir / (std::string(stem) + ".snbvmap");
    const std::filesystem::path pose_path = map_dir / (std::string(stem) + ".pose");

    if (record || !std::filesystem::exists(map_path) || !std::filesystem::exists(pose_path)) {
      std::printf("recording %s: flying the mission (S-NBV, lockstep) to %.0f s into acquisition ...\n",
                  name.c_str(), at_s);
      std::fflush(stdout);
      snbv::sim::MissionRunOptions o;
      o.mission = mission.value();
      o.stop_after_acquisition_s = at_s;
      o.mission.planner = snbv::sim::PlannerKind::kSnbv;
      o.mission.compute_time_scale = 0.0;  // deterministic recording
      o.onboard = onboard.value();
      o.scenes_dir = source("config/scenes");
      bool saved = false;
      o.at_end = [&](const snbv::mapping::SemanticTsdfMap& map, const snbv::VehicleState& s) {
        saved = snbv::mapping::saveSnapshot(map, map_path.c_str()).isOk();
        const Eigen::Vector3d x = s.q_W_B * Eigen::Vector3d::UnitX();
        std::ofstream(pose_path) << s.p_W_B.x() << " " << s.p_W_B.y() << " " << s.p_W_B.z() << " "
                                 << std::atan2(x.y(), x.x()) << " "
                                 << snbv::toSeconds(s.stamp.time_since_epoch()) << "\n";
      };
      const auto r = snbv::sim::runMission(o);
      if (r) std::printf("  recorded at %.0f s simulated\n", r.value().sim_time_s);
      if (!r || !saved) {
        std::fprintf(stderr, "recording %s failed: %s\n", name.c_str(),
                     r ? "snapshot not written" : r.error().c_str());
        return 1;
      }
    }

    auto map = snbv::mapping::SemanticTsdfMap::create(onboard.value().mapping);
    if (!map) return 1;
    if (const auto st = snbv::mapping::loadSnapshot(map_path.c_str(), **map); !st.isOk()) {
      std::fprintf(stderr, "%s: %s\n", map_path.c_str(), std::string(st.message()).c_str());
      return 1;
    }
    Recorded rec;
    {
      std::ifstream in(pose_path);
      // x y z yaw [t]: all four pose values must be there (a truncated file is refused).
      const bool read = static_cast<bool>(in >> rec.pose.p_W.x() >> rec.pose.p_W.y() >> rec.pose.p_W.z() >>
                                          rec.pose.yaw_rad);
      if (read && !(in >> rec.t_s)) rec.t_s = -1.0;  // older recordings have no time
      if (!read || !rec.pose.p_W.allFinite() || !std::isfinite(rec.pose.yaw_rad)) {
        std::fprintf(stderr, "%s: bad pose file\n", pose_path.c_str());
        return 1;
      }
    }
    const auto counts = (*map)->countStates();

    snbv::PlanningConfig pc = onboard.value().planning;
    pc.bounds = snbv::sim::flightBounds(scene.value(), pc.rrt.vehicle_radius_m);
    pc.rrt.max_time_s = 30.0;  // no deadline: the full tree and every gain are timed
    std::vector<snbv::ClassId> targets;
    for (const auto& t : mission.value().targets) targets.push_back(*snbv::classId(t));
    ThreadCpuClock cpu;
    snbv::SteadyClock wall;

    Series total, wall_total, snapshot, targets_s, clearance, tree, gains, headings, view_gains, selection,
        trajectory, evaluated;
    int acquisition = 0;
    // One planner, `plans` iterations from the recorded pose, as in flight: each grows a
    // new tree (reseeded with the previous best branch), evaluates every node and builds
    // the trajectory. The first also builds L_tgt and its distance field d (in flight that
    // happens again only when L_tgt grows enough; see NbvPlanner); it is printed apart.
    auto planner = snbv::planning::NbvPlanner::create(pc, onboard.value().perception.camera,
                                                      onboard.value().mapping.voxel_size_m, targets, cpu);
    if (!planner) return 1;
    double first_ms = 0.0, first_targets_ms = 0.0;
    for (int i = 0; i < plans; ++i) {
      const auto w0 = wall.now();
      const auto& r = (*planner)->plan(**map, rec.pose, snbv::Deadline::never());
      const double wall_ms = snbv::toSeconds(wall.now() - w0) * 1e3;
      const double all = (r.timings.snapshot_s + r.timings.total_s) * 1e3;
      if (i == 0) {
        first_ms = all;
        first_targets_ms = r.timings.targets_s * 1e3;
        acquisition += r.search_mode ? 0 : 1;
        continue;
      }
      wall_total.add(wall_ms);
      total.add(all);
      all_total.add(all);
      snapshot.add(r.timings.snapshot_s * 1e3);
      targets_s.add(r.timings.targets_s * 1e3);
      clearance.add(r.timings.clearance_s * 1e3);
      tree.add(r.timings.tree_s * 1e3);
      gains.add(r.timings.gains_s * 1e3);
      headings.add(r.timings.headings_s * 1e3);
      view_gains.add((r.timings.gains_s - r.timings.headings_s) * 1e3);
      selection.add(r.timings.selection_s * 1e3);
      trajectory.add(r.timings.trajectory_s * 1e3);
      evaluated.add(static_cast<double>(r.evaluated_nodes));
      min_views = std::min(min_views, r.evaluated_nodes);
      acquisition += r.search_mode ? 0 : 1;
    }
    std::printf(
        "\n%s, map recorded at %.0f s: %llu free, %llu occupied voxels (%.2f m); pose (%.2f, %.2f, %.2f) yaw "
        "%.2f\n",
        name.c_str(), rec.t_s, static_cast<unsigned long long>(counts.free),
        static_cast<unsigned long long>(counts.occupied), onboard.value().mapping.voxel_size_m,
        rec.pose.p_W.x(), rec.pose.p_W.y(), rec.pose.p_W.z(), rec.pose.yaw_rad);
    std::printf("%d plans, max_nodes %lld, %dx%d rays per view, %d in acquisition mode (K = 0)\n", plans,
                static_cast<long long>(pc.rrt.max_nodes), pc.gain.ray_columns, pc.gain.ray_rows, acquisition);
    std::printf("%-12s %10s %10s   (CPU time of the planning thread)\n", "part", "median ms", "p95 ms");
    const auto row = [](const char* part, Series& s) {
      std::printf("%-12s %10.2f %10.2f\n", part, s.q(0.5), s.q(0.95));
    };
    row("snapshot", snapshot);
    row("L_tgt + d", targets_s);
    row("free space", clearance);
    row("tree", tree);
    row("gains", gains);
    row("  headings", headings);
    row("  at heading", view_gains);
    row("selection", selection);
    row("trajectory", trajectory);
    row("total", total);
    row("total wall", wall_total);
    std::printf("evaluated viewpoints per plan: median %.0f, min %.0f\n", evaluated.q(0.5), evaluated.q(0.0));
    std::printf("first plan (builds L_tgt and d): %.2f ms, of which L_tgt + d %.2f ms\n", first_ms,
                first_targets_ms);
  }
  std::printf(
      "\nall maps: total median %.2f ms, p95 %.2f ms, at least %zu evaluated viewpoints per plan "
      "(target: <= 100 ms median, <= 200 ms p95, >= 100 views)\n",
      all_total.q(0.5), all_total.q(0.95), min_views);
  return 0;
}
