#include "snbv/planning/nbv_planner.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "planner_policy.hpp"
#include "snbv/planning/clearance_map.hpp"
#include "snbv/planning/gain_evaluator.hpp"
#include "snbv/planning/target_list.hpp"
#include "snbv/planning/viewpoint_tree.hpp"

namespace snbv::planning {

namespace {
constexpr std::size_t kTargetCapacity = 20000;
constexpr double kEscapeRadius_m = 0.6;  ///< how far a start that is not safe looks for a safe one
}  // namespace

/// The stretch from the measured pose back to where the tree grows (into the flight
/// volume, or out of an obstacle's clearance): space the body occupies now, flown
/// without the clearance check but never closer to anything than floor_m.
struct Recovery {
  double length_m = 0.0;
  double floor_m = -1.0;  ///< clearance the stretch keeps (−1: any)
};

struct NbvPlanner::Impl {
  Impl(const PlanningConfig& c, const CameraConfig& camera, double voxel_size_m, std::span<const ClassId> t,
       const Clock& clk)
      : config(c),
        voxel_size(voxel_size_m),
        targets(t.begin(), t.end()),
        clock(clk),
        strategy(c.termination, t.size()),
        target_list(kTargetCapacity, voxel_size_m, c.termination.max_target_extent_m),
        // Rays from anywhere in the flight volume stay inside: margin = ray length + 2 voxels.
        volume(c.bounds, voxel_size_m, camera.max_range_m + 2.0 * voxel_size_m),
        // d over exactly the volume's cells, in its layout: every voxel a view can see has
        // its d at the same index as its cell.
        distance(volume.minKey(), volume.minKey() + volume.dims() - Eigen::Vector3i::Ones(), voxel_size_m,
                 kTargetCapacity, DenseDistanceField::Layout::kBricks),
        clearance(c.bounds, voxel_size_m, c.rrt.vehicle_radius_m),
        evaluator(camera, c.gain, volume.cellCount(), c.yaw) {
    switch (c.kind) {
      case PlannerKind::kSnbv: policy = makeSnbvPolicy(config, strategy); break;
      case PlannerKind::kRhNbv: policy = makeRhNbvPolicy(config); break;
      case PlannerKind::kFrontier: policy = makeFrontierPolicy(config, voxel_size, volume, stats); break;
    }
    const auto n = static_cast<std::size_t>(c.rrt.max_nodes);
    candidates.reserve(kTargetCapacity);
    gains.resize(n);
    branch_gain.resize(n);
    branch_terms.resize(n);
    order.reserve(n);
    evaluated.resize(n);
    path.resize(n);
    seed_branch.reserve(n);
    leg.reserve(n + 1);
  }

  double elapsed(TimePoint since) const { return toSeconds(clock.now() - since); }

  /// Step 1: L_tgt maintained from the snapshot's candidates, K from the policy, and d
  /// rebuilt when L_tgt changed enough. Returns K (true = search).
  bool maintainTargets(PlanResult& r);
  /// Step 2: free space around `current` (moved to a nearby safe point when it is too close
  /// to an obstacle) and the tree from it.
  Status growTree(const Viewpoint& measured, Viewpoint& current, Recovery& recovery, Deadline deadline,
                  PlanResult& r);
  /// Step 3: gains of every node, each at its chosen heading when the policy chooses them.
  void evaluateGains(ClassId target, bool search, Deadline deadline, PlanResult& r);
  /// Step 5: the trajectory through the branch's first nodes; the rest seeds the next tree.
  void buildTrajectory(const Selection& sel, const Viewpoint& measured, const Recovery& recovery,
                       PlanResult& r);
  /// The heading window of node i: within reach of its parent's heading on its edge.
  HeadingWindow headingWindow(std::uint32_t i) const;

  PlanningConfig config;
  double voxel_size;
  std::vector<ClassId> targets;
  const Clock& clock;
  AdaptiveStrategy strategy;
  TargetList target_list;
  PlanningVolume volume;
  TargetDistanceField distance;
  ClearanceMap clearance;
  GainEvaluator evaluator;
  std::unique_ptr<ViewpointTree> tree;
  std::unique_ptr<PlannerPolicy> policy;
  std::vector<VoxelKey> candidates;
  std::vector<NodeGain> gains;
  std::vector<double> branch_gain;
  std::vector<SemanticTerms> branch_terms;
  std::vector<std::uint32_t> order;  ///< nodes sorted by depth (parents first)
  std::vector<std::uint8_t> evaluated;
  std::vector<std::uint32_t> path;
  std::vector<Viewpoint> seed_branch;
  std::vector<Viewpoint> leg;    ///< measured pose, then the nodes flown this plan
  std::size_t field_voxels = 0;  ///< |L_tgt| when the distance field was last built
  bool has_snapshot = false;
  ClassId snapshot_target = kBackgroundClass;
  double snapshot_s = 0.0;
  PlanResult result;
  PlannerStats stats;
};

NbvPlanner::NbvPlanner(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
NbvPlanner::~NbvPlanner() = default;

double NbvPlanner::gridBytes(const PlanningConfig& c, const CameraConfig& camera,
                             double voxel_size_m) noexcept {
  // The volume's margin as Impl sizes it: ray length + 2 voxels.
  const double cells =
      PlanningVolume::cellCountFor(c.bounds, voxel_size_m, camera.max_range_m + 2.0 * voxel_size_m);
  // Per cell: the state byte, 1/64 brick flag, the float d² of the distance field, two
  // seen bits; the frontier planner adds a u32 label.
  const double per_cell = 1.0 + 1.0 / 64.0 + 4.0 + 2.0 / 8.0 + (c.kind == PlannerKind::kFrontier ? 4.0 : 0.0);
  // The clearance cache: one byte per voxel of the flight volume and its pad.
  const double pad = 2.0 * (std::ceil(c.rrt.vehicle_radius_m / voxel_size_m) + 2.0);
  double box = 1.0;
  for (std::size_t i = 0; i < 3; ++i)
    box *= std::ceil((c.bounds.max_m[i] - c.bounds.min_m[i]) / voxel_size_m) + pad;
  return cells * per_cell + box;
}

Result<std::unique_ptr<NbvPlanner>> NbvPlanner::create(const PlanningConfig& config,
                                                       const CameraConfig& camera, double voxel_size_m,
                                                       std::span<const ClassId> targets, const Clock& clock) {
  if (targets.empty())
    return Err{Status(StatusCode::kInvalidArgument, "the planner needs at least one target")};
  if (!(voxel_size_m > 0.0)) return Err{Status(StatusCode::kInvalidArgument, "voxel size must be positive")};
  auto impl = std::make_unique<Impl>(config, camera, voxel_size_m, targets, clock);
  auto tree = ViewpointTree::create(impl->policy->treeConfig(config.rrt), config.bounds);
  if (!tree) return Err{tree.error()};
  impl->tree = std::move(tree).value();
  return std::unique_ptr<NbvPlanner>(new NbvPlanner(std::move(impl)));
}

const PlanResult& NbvPlanner::last() const noexcept {
  return impl_->result;
}
const PlannerStats& NbvPlanner::stats() const noexcept {
  return impl_->stats;
}
const AdaptiveStrategy& NbvPlanner::strategy() const noexcept {
  return impl_->strategy;
}
std::span<const Eigen::Vector3i> NbvPlanner::targetVoxels() const noexcept {
  return impl_->target_list.voxels();
}

void NbvPlanner::snapshot(const mapping::SemanticTsdfMap& map) noexcept {
  Impl& m = *impl_;
  const TimePoint t = m.clock.now();
  const ClassId target = m.targets[std::min(m.strategy.targetIndex(), m.targets.size() - 1)];
  m.candidates.clear();
  const auto min_conf = static_cast<float>(m.config.termination.min_label_confidence);
  map.forEachVoxelOfClass(
      target, min_conf,
      [&](const mapping::GridIndex& v, const mapping::TsdfVoxel& tsdf, const mapping::LabelVoxel&) {
        if (m.candidates.size() < m.candidates.capacity() &&
            map.stateOf(tsdf) == mapping::VoxelState::kOccupied) {
          m.candidates.emplace_back(v.x, v.y, v.z);
        }
      });
  m.volume.rebuild(map, target);
  m.snapshot_target = target;
  m.has_snapshot = true;
  m.snapshot_s = m.elapsed(t);
}

const PlanResult& NbvPlanner::plan(const mapping::SemanticTsdfMap& map, const Viewpoint& current,
                                   Deadline deadline) noexcept {
  snapshot(map);
  return plan(current, deadline);
}

const PlanResult& NbvPlanner::plan(const Viewpoint& measured, Deadline deadline) noexcept {
  Impl& m = *impl_;
  // The tree grows from the measured pose clamped into the flight volume: a vehicle that
  // sagged or drifted a few centimetres out of it (tracking error) is planned back in
  // rather than held outside, where no view is reachable. Holds are at that point too, so
  // repeated holds cannot ratchet the vehicle away (a hold at the measured position
  // would follow the sag).
  Viewpoint current = measured;
  for (int a = 0; a < 3; ++a) {
    const auto i = static_cast<std::size_t>(a);
    current.p_W[a] =
        std::clamp(current.p_W[a], m.config.bounds.min_m[i] + 1e-3, m.config.bounds.max_m[i] - 1e-3);
  }
  Recovery recovery{(current.p_W - measured.p_W).norm(), -1.0};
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
  r.frontier_clusters = 0;
  r.goal = current;
  (void)r.trajectory.build(
      std::span(&current, 1), m.config.limits, [](const Eigen::Vector3d&) { return true; }, 1.0);

  r.timings.snapshot_s = m.snapshot_s;
  if (m.policy->mode() == Mode::kDone) {
    r.mode = Mode::kDone;
    ++m.stats.holds;
    return r;
  }
  const ClassId target = m.targets[std::min(m.policy->targetIndex(), m.targets.size() - 1)];
  if (!m.has_snapshot || m.snapshot_target != target) {
    // No snapshot yet, or it was taken for the previous target (the plan before switched):
    // hold until the next snapshot.
    r.status = {StatusCode::kUnavailable, "no map snapshot for the current target"};
    r.mode = m.policy->mode();
    ++m.stats.holds;
    r.timings.total_s = m.elapsed(t0);
    return r;
  }

  const bool search = m.maintainTargets(r);                                   // 1. L_tgt and K
  const Status grown = m.growTree(measured, current, recovery, deadline, r);  // 2. free space, tree
  m.evaluateGains(target, search, deadline, r);                               // 3. gains (and headings)

  // 4. The policy's choice.
  TimePoint t = m.clock.now();
  PlanState state{m.config, m.tree->nodes(), m.gains, m.evaluated, m.order, m.branch_gain, m.branch_terms};
  state.vehicle_W = current.p_W;
  state.tree_complete = grown.isOk();
  state.evaluated_nodes = r.evaluated_nodes;
  const Selection sel = m.policy->select(state, search);
  if (sel.event != StrategyEvent::kNone) r.event = sel.event;
  r.mode = sel.mode;
  r.search_mode = sel.search;
  r.target_index = m.policy->targetIndex();
  r.frontier_clusters = sel.frontier_clusters;
  r.timings.selection_s = m.elapsed(t);

  // 5. Receding horizon.
  t = m.clock.now();
  m.seed_branch.clear();
  if (!grown.isOk()) {
    r.status = grown;
  } else if (sel.best == kNoParent) {
    if (r.mode != Mode::kDone) r.status = {StatusCode::kUnavailable, "no informative view reachable"};
  } else {
    m.buildTrajectory(sel, measured, recovery, r);
  }
  if (!r.status.isOk() || sel.best == kNoParent) {
    ++m.stats.holds;
    r.goal = current;
    (void)r.trajectory.build(
        std::span(&current, 1), m.config.limits, [](const Eigen::Vector3d&) { return true; }, 1.0);
  }
  r.timings.trajectory_s = m.elapsed(t);
  r.timings.total_s = m.elapsed(t0);
  if (deadline.expired()) {
    r.overrun = true;
    ++m.stats.overruns;
  }
  return r;
}

bool NbvPlanner::Impl::maintainTargets(PlanResult& r) {
  const TimePoint t = clock.now();
  if (policy->clearTargetList()) target_list.clear();
  const std::size_t before = target_list.size();
  const std::size_t size = target_list.update(candidates);
  const bool search = policy->beginPlan(size, r.event);
  if (size != before) {
    // d is rebuilt (an exact transform over the volume, tens of ms) when L_tgt lost a voxel
    // the field was built from, grew by more than 10 % since, or gained a voxel farther
    // than one 26-neighbour step (√3 voxels) from it. Otherwise the field of the previous
    // list is kept: then d is never smaller than the exact distance and at most √3 voxels
    // (0.17 m at 0.10 m) larger, since every new voxel lies that close to an old one.
    bool rebuild = field_voxels == 0 || size < field_voxels || size * 10 > field_voxels * 11;
    if (!rebuild) {
      std::size_t kept = 0;
      for (const VoxelKey& v : target_list.voxels()) {
        const float d2 = distance.distance2Voxels(v);
        if (d2 < 0.0f || d2 > 3.0f) {
          rebuild = true;
          break;
        }
        kept += d2 == 0.0f ? 1 : 0;
      }
      rebuild = rebuild || kept < field_voxels;
    }
    if (rebuild) {
      distance.rebuild(target_list.voxels());
      field_voxels = size;
      ++stats.distance_rebuilds;
    }
  }
  r.target_voxels = size;
  r.timings.targets_s = elapsed(t);
  return search;
}

Status NbvPlanner::Impl::growTree(const Viewpoint& measured, Viewpoint& current, Recovery& recovery,
                                  Deadline deadline, PlanResult& r) {
  TimePoint t = clock.now();
  // The body's own space counts as free: radius plus two voxels, so the start is safe.
  clearance.rebuild(volume, current.p_W, config.rrt.vehicle_radius_m + 2.0 * voxel_size);
  if (!clearance.isSafe(current.p_W)) {
    // Closer to an obstacle than the clearance (the vehicle drifted, or a surface was
    // mapped next to it): grow from the nearest safe point within kEscapeRadius_m,
    // reached by a straight stretch that never comes closer to anything than the vehicle
    // is now. Otherwise the tree could not grow and the vehicle would hold there forever.
    const double c0 = clearance.clearance_m(current.p_W);
    const double floor_m = c0 - 0.5 * voxel_size;
    const int k = static_cast<int>(std::ceil(kEscapeRadius_m / voxel_size));
    double best_d = INFINITY;
    Eigen::Vector3d best_p = current.p_W;
    for (int dz = -k; dz <= k; ++dz)
      for (int dy = -k; dy <= k; ++dy)
        for (int dx = -k; dx <= k; ++dx) {
          const Eigen::Vector3d p = current.p_W + Eigen::Vector3d(dx, dy, dz) * voxel_size;
          const double d = (p - current.p_W).norm();
          if (d > kEscapeRadius_m || d >= best_d || !clearance.isSafe(p)) continue;
          bool keeps = true;
          const int n = static_cast<int>(std::ceil(d / (0.5 * voxel_size)));
          for (int j = 1; keeps && j < n; ++j) {
            keeps = clearance.clearance_m(current.p_W + (p - current.p_W) * (static_cast<double>(j) / n)) >=
                    floor_m;
          }
          if (!keeps) continue;
          best_d = d;
          best_p = p;
        }
    if (std::isfinite(best_d)) {
      current.p_W = best_p;
      recovery.length_m = (current.p_W - measured.p_W).norm();
      recovery.floor_m = floor_m;
      ++stats.escapes;
    }
  }
  r.timings.clearance_s = elapsed(t);
  t = clock.now();
  FreeSpace fs;
  fs.point_free = [&](const Eigen::Vector3d& p) { return clearance.isSafe(p); };
  fs.segment_free = [&](const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
    return clearance.segmentSafe(a, b);
  };
  // The tree may use 40 % of the time left, the rest is for the gains.
  const Deadline tree_deadline =
      deadline.isNever() ? deadline : Deadline(clock, t + (deadline.at() - t) * 2 / 5);
  const Status grown = tree->grow(current, seed_branch, fs, tree_deadline);
  r.timings.tree_s = elapsed(t);
  const auto nodes = tree->nodes();
  r.tree_nodes = nodes.size();
  // Parents before children, for the heading choice and the branch sums.
  order.resize(nodes.size());
  for (std::size_t i = 0; i < nodes.size(); ++i) order[i] = static_cast<std::uint32_t>(i);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::uint32_t a, std::uint32_t b) { return nodes[a].depth < nodes[b].depth; });
  return grown;
}

HeadingWindow NbvPlanner::Impl::headingWindow(std::uint32_t i) const {
  const auto nodes = tree->nodes();
  const TreeNode& n = nodes[i];
  const int turns = config.rrt.turn_candidates;
  if (n.parent == 0 && n.edge_m <= 0.0 && turns > 0) {
    // A turn in place: its own sector of the circle, so that together they cover it.
    return {n.viewpoint.yaw_rad, std::numbers::pi / (turns + 1)};
  }
  // The headings the vehicle reaches on the edge within the yaw-rate limit, in the time
  // the trajectory takes to fly the edge (at the planned fraction of the limits).
  const LimitsConfig& l = config.limits;
  const double m = l.tracking_margin;
  const double t_s = minTranslationTime_s(n.edge_m, m * l.max_velocity_mps, m * l.max_acceleration_mps2);
  return {nodes[n.parent].viewpoint.yaw_rad, m * l.max_yaw_rate_radps * t_s};
}

void NbvPlanner::Impl::evaluateGains(ClassId target, bool search, Deadline deadline, PlanResult& r) {
  const TimePoint t = clock.now();
  const auto nodes = tree->nodes();
  GainContext ctx{&volume, target, &distance, !search, /*skip_free_start=*/true};
  // The explored space V: the flight volume grown by a margin (its walls, floor and
  // ceiling), outside which UNKNOWN is never to be seen. Search plans use Visible only
  // (count_margin_m), acquisition plans Semantic only (s_unknown_margin_m, when set).
  const double margin_m = !search && config.gain.s_unknown_margin_m >= 0.0 ? config.gain.s_unknown_margin_m
                                                                           : config.gain.count_margin_m;
  if (margin_m >= 0.0) {
    const auto key = [&](double v_m, double grow_m) {
      return static_cast<int>(std::floor((v_m + grow_m) / voxel_size));
    };
    const double g = margin_m;
    const auto& b = config.bounds;
    ctx.count_min = {key(b.min_m[0], -g), key(b.min_m[1], -g), key(b.min_m[2], -g)};
    ctx.count_max = {key(b.max_m[0], g), key(b.max_m[1], g), key(b.max_m[2], g)};
  }
  if (!search && !target_list.empty()) {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (const VoxelKey& k : target_list.voxels()) sum += (k.cast<double>().array() + 0.5).matrix();
    ctx.target_centre_W = sum * (voxel_size / static_cast<double>(target_list.size()));
  }
  std::fill(evaluated.begin(), evaluated.end(), std::uint8_t{0});
  evaluated[0] = 1;
  const bool scores = policy->scoresViews();
  const bool headings = scores && policy->choosesHeadings();
  double headings_s = 0.0;
  for (const std::uint32_t i : order) {
    if (i == 0) continue;
    if (!scores) {  // the frontier planner scores no views
      evaluated[i] = 1;
      continue;
    }
    if (deadline.expired()) break;
    Viewpoint view = nodes[i].viewpoint;
    if (headings) {
      const TimePoint th = clock.now();
      view.yaw_rad = evaluator.chooseHeading(ctx, view.p_W, headingWindow(i)).yaw_rad;
      tree->setYaw(i, view.yaw_rad);
      headings_s += elapsed(th);
    }
    gains[i] = evaluator.evaluate(ctx, view);
    evaluated[i] = 1;
    ++r.evaluated_nodes;
  }
  r.timings.headings_s = headings_s;
  r.timings.gains_s = elapsed(t);
}

void NbvPlanner::Impl::buildTrajectory(const Selection& sel, const Viewpoint& measured,
                                       const Recovery& recovery, PlanResult& r) {
  const auto nodes = tree->nodes();
  const std::size_t len = tree->branch(sel.best, path);
  r.best_gain = branch_gain[sel.best];
  r.best_terms = branch_terms[sel.best];
  const std::size_t last = std::min(policy->lastFlown(std::span(path).first(len), nodes, sel.search),
                                    Trajectory::kMaxViewpoints - 2);
  r.goal = nodes[path[last]].viewpoint;
  if (!std::isnan(sel.goal_yaw_rad)) r.goal.yaw_rad = sel.goal_yaw_rad;
  for (std::size_t i = last + 1; i < len; ++i) seed_branch.push_back(nodes[path[i]].viewpoint);
  leg.clear();
  leg.push_back(measured);
  // Back to the tree's root first when the plan started elsewhere (into the flight
  // volume, out of an obstacle's clearance): the edges after it are the tree's, checked
  // free, and the stretch before it is the recovery, which the check below admits.
  if (recovery.length_m > 0.0) leg.push_back(nodes[0].viewpoint);
  for (std::size_t i = 1; i < last; ++i) leg.push_back(nodes[path[i]].viewpoint);
  leg.push_back(r.goal);
  // Several nodes: straight through where the clearance allows (rrt.straighten_m); the
  // recovery stretch, when there is one, stays as it is.
  const std::size_t first = recovery.length_m > 0.0 ? 1 : 0;
  leg.resize(straighten(
      leg, first, config.rrt.straighten_m, [&](const Eigen::Vector3d& p) { return clearance.isSafe(p); },
      0.5 * voxel_size));
  LimitsConfig planned = config.limits;
  planned.max_velocity_mps *= planned.tracking_margin;
  planned.max_acceleration_mps2 *= planned.tracking_margin;
  planned.max_yaw_rate_radps *= planned.tracking_margin;
  // The leg starts at the measured pose: the stretch back into the flight volume (within
  // recovery.length_m of it, space the body occupies now) needs no clearance check.
  const Status built = r.trajectory.build(
      leg, planned,
      [&](const Eigen::Vector3d& p) {
        return clearance.isSafe(p) || (recovery.length_m > 0.0 &&
                                       (p - measured.p_W).norm() <= recovery.length_m + 0.5 * voxel_size &&
                                       clearance.clearance_m(p) >= recovery.floor_m);
      },
      0.5 * voxel_size);
  if (!built.isOk()) {
    r.status = built;
    seed_branch.clear();
  }
}

}  // namespace snbv::planning
