// Planning-time benchmark: one full planning iteration (L_tgt, free-space field, tree,
// gains at every node, selection, trajectory) on a mid-mission map, on one core.
// Prints median and p95 of each part. Not a test: run it by hand or from the README.
//
//   build/default/tests/planning/planning_benchmark [plans] [max_nodes]
//
// The map: the furnished 10 × 10 × 2.5 m room of the mapping tests, integrated from the
// first 30 poses of its path (424 × 240 depth + labels), so part of the room, and part of
// the person in it, is known.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "snbv/common/clock.hpp"
#include "snbv/mapping/integrator.hpp"
#include "snbv/mapping/map.hpp"
#include "snbv/planning/gain_evaluator.hpp"
#include "snbv/planning/nbv_planner.hpp"
#include "synthetic_scene.hpp"

namespace {

struct Series {
  std::vector<double> v;
  void add(double x) { v.push_back(x); }
  double q(double p) {
    std::sort(v.begin(), v.end());
    return v.empty() ? 0.0 : v[std::min(v.size() - 1, static_cast<std::size_t>(p * static_cast<double>(v.size() - 1) + 0.5))];
  }
};

}  // namespace

int main(int argc, char** argv) {
  const int plans = argc > 1 ? std::atoi(argv[1]) : 30;
  const int max_nodes = argc > 2 ? std::atoi(argv[2]) : 150;
  namespace mt = snbv::mapping::testing;

  snbv::MappingConfig mc;
  mc.voxel_size_m = 0.10;
  mc.pool_blocks = 16384;
  auto map = snbv::mapping::SemanticTsdfMap::create(mc);
  if (!map) return 1;
  auto integrator = snbv::mapping::DepthIntegrator::create(**map);
  if (!integrator) return 1;
  const mt::Scene scene = mt::furnishedRoom();
  const auto path = mt::roomPath(100);
  const auto k = mt::d435Intrinsics(424, 240);
  for (int i = 0; i < 30; ++i) {
    const auto frame = mt::render(scene, k, path[static_cast<std::size_t>(i)]);
    const auto labels = frame.labels();
    (void)(*integrator)->integrate(frame.depth(), &labels);
  }
  const auto counts = (*map)->countStates();

  snbv::PlanningConfig pc;
  pc.bounds.min_m = {0.3, 0.3, 0.4};
  pc.bounds.max_m = {9.7, 9.7, 2.1};
  pc.rrt.max_nodes = max_nodes;
  pc.rrt.max_time_s = 10.0;
  snbv::SteadyClock clock;
  const snbv::ClassId targets[] = {1};  // person
  auto planner = snbv::planning::NbvPlanner::create(pc, snbv::CameraConfig{}, mc.voxel_size_m, targets, clock);
  if (!planner) return 1;

  const Eigen::Isometry3d& T = path[29];
  const Eigen::Vector3d ahead = T.rotation() * Eigen::Vector3d::UnitZ();
  const snbv::planning::Viewpoint start{T.translation(), std::atan2(ahead.y(), ahead.x())};

  {
    // Cost of one view on its own, to see the per-voxel cost.
    snbv::planning::PlanningVolume vol(pc.bounds, mc.voxel_size_m, 5.2);
    vol.rebuild(**map, 1);
    snbv::planning::GainEvaluator eval(snbv::CameraConfig{}, pc.gain, vol.cellCount());
    snbv::planning::GainContext ctx{&vol, 1, nullptr, false};
    const auto t0 = clock.now();
    double v = 0;
    for (int i = 0; i < 20; ++i) v += eval.evaluate(ctx, {start.p_W, start.yaw_rad + 0.3 * i}).visible;
    const double per_view = snbv::toSeconds(clock.now() - t0) / 20;
    std::printf("one view (search): %.3f ms, %.0f voxel visits, %.1f ns per visit (visible %.0f)\n", per_view * 1e3,
                static_cast<double>(eval.voxelsVisited()) / 20, per_view * 1e9 * 20 / static_cast<double>(eval.voxelsVisited()), v / 20);
  }
  Series total, snapshot, targets_s, clearance, tree, gains, selection, trajectory, evaluated;
  int acquisition = 0;
  for (int i = 0; i < plans; ++i) {
    const auto& r = (*planner)->plan(**map, start, snbv::Deadline::never());
    total.add(r.timings.total_s * 1e3);
    snapshot.add(r.timings.snapshot_s * 1e3);
    targets_s.add(r.timings.targets_s * 1e3);
    clearance.add(r.timings.clearance_s * 1e3);
    tree.add(r.timings.tree_s * 1e3);
    gains.add(r.timings.gains_s * 1e3);
    selection.add(r.timings.selection_s * 1e3);
    trajectory.add(r.timings.trajectory_s * 1e3);
    evaluated.add(static_cast<double>(r.evaluated_nodes));
    acquisition += r.search_mode ? 0 : 1;
  }
  std::printf("planning benchmark: furnished room, 30 frames integrated (%llu free, %llu occupied voxels at %.2f m)\n",
              static_cast<unsigned long long>(counts.free), static_cast<unsigned long long>(counts.occupied),
              mc.voxel_size_m);
  std::printf("%d plans, max_nodes %d, %dx%d rays per view, %d in acquisition mode\n", plans, max_nodes,
              pc.gain.ray_columns, pc.gain.ray_rows, acquisition);
  std::printf("%-12s %10s %10s\n", "part", "median ms", "p95 ms");
  const auto row = [](const char* name, Series& s) { std::printf("%-12s %10.2f %10.2f\n", name, s.q(0.5), s.q(0.95)); };
  row("snapshot", snapshot);
  row("L_tgt", targets_s);
  row("free space", clearance);
  row("tree", tree);
  row("gains", gains);
  row("selection", selection);
  row("trajectory", trajectory);
  row("total", total);
  std::printf("evaluated viewpoints per plan: median %.0f\n", evaluated.q(0.5));
  return 0;
}
