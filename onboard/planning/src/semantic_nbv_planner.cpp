#include "snbv/planning/semantic_nbv_planner.hpp"

#include <algorithm>
#include <cmath>

#include "snbv/planning/clearance_map.hpp"
#include "snbv/planning/gain_evaluator.hpp"
#include "snbv/planning/target_list.hpp"
#include "snbv/planning/viewpoint_tree.hpp"

namespace snbv::planning {

namespace {
constexpr std::size_t kTargetCapacity = 20000;
}

struct SemanticNbvPlanner::Impl {
  Impl(const PlanningConfig& c, const CameraConfig& camera, double voxel_size_m, std::span<const ClassId> t,
       const Clock& clk, std::unique_ptr<ViewpointTree> tr)
      : config(c), voxel_size(voxel_size_m), targets(t.begin(), t.end()), clock(clk), strategy(c.termination, t.size()),
        target_list(kTargetCapacity, voxel_size_m, c.termination.max_target_extent_m),
        distance(keyOf(c.bounds.min_m, voxel_size_m, -1), keyOf(c.bounds.max_m, voxel_size_m, 1), voxel_size_m,
                 kTargetCapacity),
        clearance(c.bounds, voxel_size_m, c.rrt.vehicle_radius_m),
        // Rays from anywhere in the flight volume stay inside: margin = ray length + 2 voxels.
        volume(c.bounds, voxel_size_m, camera.max_range_m + 2.0 * voxel_size_m),
        evaluator(camera, c.gain, volume.cellCount()),
        tree(std::move(tr)) {
    const auto n = static_cast<std::size_t>(c.rrt.max_nodes);
    candidates.reserve(kTargetCapacity);
    gains.resize(n);
    branch_gain.resize(n);
    branch_terms.resize(n);
    order.reserve(n);
    evaluated.resize(n);
    path.resize(n);
    seed_branch.reserve(n);
  }

  static VoxelKey keyOf(const std::array<double, 3>& p, double v, int pad) {
    // The distance field spans the flight volume plus the ray length, so every voxel a
    // view can see is inside it.
    const double margin = 6.0;
    return {static_cast<int>(std::floor((p[0] + pad * margin) / v)), static_cast<int>(std::floor((p[1] + pad * margin) / v)),
            static_cast<int>(std::floor((p[2] + pad * margin) / v))};
  }

  double elapsed(TimePoint since) const { return toSeconds(clock.now() - since); }

  /// Eq. 7 accumulated down the tree for every node whose ancestors were all evaluated;
  /// returns the best node (kNoParent if none has positive gain).
  std::uint32_t select(bool search) {
    const auto nodes = tree->nodes();
    std::uint32_t best = kNoParent;
    double best_gain = 0.0;
    for (const std::uint32_t i : order) {
      const TreeNode& n = nodes[i];
      if (i == 0) {
        branch_gain[0] = 0.0;
        branch_terms[0] = {};
        continue;
      }
      if (!evaluated[i] || !evaluated[n.parent]) {
        evaluated[i] = 0;  // a branch through an unevaluated node is not a candidate
        continue;
      }
      const NodeGain& g = gains[i];
      const double term = search ? g.visible * edgeFactor(config.gain.lambda_o, n.edge_m, config.gain.min_edge_m)
                                 : g.semantic.total() * edgeFactor(config.gain.lambda_l, n.edge_m, config.gain.min_edge_m);
      branch_gain[i] = branch_gain[n.parent] + term;
      branch_terms[i] = branch_terms[n.parent];
      branch_terms[i] += g.semantic;
      if (branch_gain[i] > best_gain) {
        best_gain = branch_gain[i];
        best = i;
      }
    }
    return best;
  }

  PlanningConfig config;
  double voxel_size;
  std::vector<ClassId> targets;
  const Clock& clock;
  AdaptiveStrategy strategy;
  TargetList target_list;
  TargetDistanceField distance;
  ClearanceMap clearance;
  PlanningVolume volume;
  GainEvaluator evaluator;
  std::unique_ptr<ViewpointTree> tree;
  std::vector<VoxelKey> candidates;
  std::vector<NodeGain> gains;
  std::vector<double> branch_gain;
  std::vector<SemanticTerms> branch_terms;
  std::vector<std::uint32_t> order;  ///< nodes sorted by depth (parents first)
  std::vector<std::uint8_t> evaluated;
  std::vector<std::uint32_t> path;
  std::vector<Viewpoint> seed_branch;
  PlanResult result;
  PlannerStats stats;
};

SemanticNbvPlanner::SemanticNbvPlanner(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
SemanticNbvPlanner::~SemanticNbvPlanner() = default;

Result<std::unique_ptr<SemanticNbvPlanner>> SemanticNbvPlanner::create(const PlanningConfig& config,
                                                                       const CameraConfig& camera, double voxel_size_m,
                                                                       std::span<const ClassId> targets,
                                                                       const Clock& clock) {
  if (targets.empty()) return Err{Status(StatusCode::kInvalidArgument, "the planner needs at least one target")};
  if (!(voxel_size_m > 0.0)) return Err{Status(StatusCode::kInvalidArgument, "voxel size must be positive")};
  auto tree = ViewpointTree::create(config.rrt, config.bounds);
  if (!tree) return Err{tree.error()};
  auto impl = std::make_unique<Impl>(config, camera, voxel_size_m, targets, clock, std::move(tree).value());
  return std::unique_ptr<SemanticNbvPlanner>(new SemanticNbvPlanner(std::move(impl)));
}

const PlanResult& SemanticNbvPlanner::last() const noexcept { return impl_->result; }
const PlannerStats& SemanticNbvPlanner::stats() const noexcept { return impl_->stats; }
const AdaptiveStrategy& SemanticNbvPlanner::strategy() const noexcept { return impl_->strategy; }
std::span<const Eigen::Vector3i> SemanticNbvPlanner::targetVoxels() const noexcept { return impl_->target_list.voxels(); }

const PlanResult& SemanticNbvPlanner::plan(const mapping::SemanticTsdfMap& map, const Viewpoint& current,
                                           Deadline deadline) noexcept {
  Impl& m = *impl_;
  PlanResult& r = m.result;
  const TimePoint t0 = m.clock.now();
  ++m.stats.plans;
  r.status = Status::ok();
  r.event = StrategyEvent::kNone;
  r.overrun = false;
  r.timings = {};
  r.evaluated_nodes = 0;
  r.best_gain = 0.0;
  r.best_terms = {};
  r.goal = current;
  (void)r.trajectory.build(std::span(&current, 1), m.config.limits, [](const Eigen::Vector3d&) { return true; }, 1.0);

  if (m.strategy.mode() == Mode::kDone) {
    r.mode = Mode::kDone;
    ++m.stats.holds;
    return r;
  }

  // 1. L_tgt and K.
  TimePoint t = m.clock.now();
  if (m.strategy.shouldClearTargetList()) m.target_list.clear();
  const ClassId target = m.targets[std::min(m.strategy.targetIndex(), m.targets.size() - 1)];
  m.candidates.clear();
  const auto min_conf = static_cast<float>(m.config.termination.min_label_confidence);
  map.forEachVoxelOfClass(target, min_conf, [&](const mapping::GridIndex& v, const mapping::TsdfVoxel& tsdf,
                                                 const mapping::LabelVoxel&) {
    if (m.candidates.size() < m.candidates.capacity() && map.stateOf(tsdf) == mapping::VoxelState::kOccupied) {
      m.candidates.emplace_back(v.x, v.y, v.z);
    }
  });
  const std::size_t before = m.target_list.size();
  const std::size_t size = m.target_list.update(m.candidates);
  const bool search = m.strategy.beginPlan(size);
  r.event = m.strategy.lastBeginEvent();
  if (size != before || size == 0) {
    m.distance.rebuild(m.target_list.voxels());
    m.evaluator.resetDiscounts();
  }
  r.target_voxels = size;
  r.timings.targets_s = m.elapsed(t);

  // 2. Free space and the tree.
  t = m.clock.now();
  // The body's own space counts as free: radius plus two voxels, so the start is safe.
  m.volume.rebuild(map, target);
  m.clearance.rebuild(m.volume, current.p_W, m.config.rrt.vehicle_radius_m + 2.0 * m.voxel_size);
  r.timings.clearance_s = m.elapsed(t);
  t = m.clock.now();
  FreeSpace fs;
  fs.point_free = [&](const Eigen::Vector3d& p) { return m.clearance.isSafe(p); };
  fs.segment_free = [&](const Eigen::Vector3d& a, const Eigen::Vector3d& b) { return m.clearance.segmentSafe(a, b); };
  // The tree may use 40 % of the time left, the rest is for the gains.
  const Deadline tree_deadline =
      deadline.isNever() ? deadline : Deadline(m.clock, t + (deadline.at() - t) * 2 / 5);
  const Status grown = m.tree->grow(current, m.seed_branch, fs, tree_deadline);
  r.timings.tree_s = m.elapsed(t);
  const auto nodes = m.tree->nodes();
  r.tree_nodes = nodes.size();

  // 3. Gains at every node (anytime: stop at the deadline).
  t = m.clock.now();
  GainContext ctx{&map, &m.volume, target, &m.distance, !search};
  std::fill(m.evaluated.begin(), m.evaluated.end(), std::uint8_t{0});
  m.evaluated[0] = 1;
  for (std::size_t i = 1; i < nodes.size(); ++i) {
    if (deadline.expired()) break;
    m.gains[i] = m.evaluator.evaluate(ctx, nodes[i].viewpoint);
    m.evaluated[i] = 1;
    ++r.evaluated_nodes;
  }
  r.timings.gains_s = m.elapsed(t);

  // 4. Best branch, termination criterion, re-selection when K changed.
  t = m.clock.now();
  m.order.resize(nodes.size());
  for (std::size_t i = 0; i < nodes.size(); ++i) m.order[i] = static_cast<std::uint32_t>(i);
  std::stable_sort(m.order.begin(), m.order.end(),
                   [&](std::uint32_t a, std::uint32_t b) { return nodes[a].depth < nodes[b].depth; });
  std::uint32_t best = m.select(search);
  bool used_search = search;
  if (best != kNoParent) {
    const StrategyEvent end_event = m.strategy.endPlan(m.branch_terms[best]);
    if (end_event != StrategyEvent::kNone) r.event = end_event;
    if (m.strategy.mode() == Mode::kDone) {
      best = kNoParent;
    } else if (m.strategy.searchMode() != search) {
      used_search = m.strategy.searchMode();
      best = m.select(used_search);
    }
  }
  r.mode = m.strategy.mode();
  r.search_mode = used_search;
  r.target_index = m.strategy.targetIndex();
  r.timings.selection_s = m.elapsed(t);

  // 5. Receding horizon: fly to b_1, keep b_2.. for the next tree.
  t = m.clock.now();
  m.seed_branch.clear();
  if (!grown.isOk()) {
    r.status = grown;
  } else if (best == kNoParent) {
    if (r.mode != Mode::kDone) r.status = {StatusCode::kUnavailable, "no informative view reachable"};
  } else {
    const std::size_t len = m.tree->branch(best, m.path);
    r.best_gain = m.branch_gain[best];
    r.best_terms = m.branch_terms[best];
    r.goal = nodes[m.path[1]].viewpoint;
    for (std::size_t i = 2; i < len; ++i) m.seed_branch.push_back(nodes[m.path[i]].viewpoint);
    const Viewpoint leg[2] = {current, r.goal};
    const Status built = r.trajectory.build(leg, m.config.limits,
                                            [&](const Eigen::Vector3d& p) { return m.clearance.isSafe(p); },
                                            0.5 * m.voxel_size);
    if (!built.isOk()) {
      r.status = built;
      m.seed_branch.clear();
    }
  }
  if (!r.status.isOk() || best == kNoParent) {
    ++m.stats.holds;
    r.goal = current;
    (void)r.trajectory.build(std::span(&current, 1), m.config.limits, [](const Eigen::Vector3d&) { return true; }, 1.0);
  }
  r.timings.trajectory_s = m.elapsed(t);
  r.timings.total_s = m.elapsed(t0);
  if (deadline.expired()) {
    r.overrun = true;
    ++m.stats.overruns;
  }
  return r;
}

}  // namespace snbv::planning
