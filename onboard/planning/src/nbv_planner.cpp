#include "snbv/planning/nbv_planner.hpp"

#include <algorithm>
#include <cmath>

#include "snbv/planning/clearance_map.hpp"
#include "snbv/planning/gain_evaluator.hpp"
#include "snbv/planning/target_list.hpp"
#include "snbv/planning/viewpoint_tree.hpp"

namespace snbv::planning {

namespace {
constexpr std::size_t kTargetCapacity = 20000;
constexpr double kEscapeRadius_m = 0.6;
constexpr double kFrontierSameM = 0.3;  ///< frontier clusters whose centroids are this close are the same  ///< how far a start that is not safe looks for a safe one
}

struct NbvPlanner::Impl {
  Impl(const PlanningConfig& c, const CameraConfig& camera, double voxel_size_m, std::span<const ClassId> t,
       const Clock& clk, std::unique_ptr<ViewpointTree> tr)
      : config(c), voxel_size(voxel_size_m), targets(t.begin(), t.end()), clock(clk), strategy(c.termination, t.size()),
        target_list(kTargetCapacity, voxel_size_m, c.termination.max_target_extent_m),
        // Rays from anywhere in the flight volume stay inside: margin = ray length + 2 voxels.
        volume(c.bounds, voxel_size_m, camera.max_range_m + 2.0 * voxel_size_m),
        // d over exactly the volume's cells, in its layout: every voxel a view can see has
        // its d at the same index as its cell.
        distance(volume.minKey(), volume.minKey() + volume.dims() - Eigen::Vector3i::Ones(), voxel_size_m,
                 kTargetCapacity, DenseDistanceField::Layout::kBricks),
        clearance(c.bounds, voxel_size_m, c.rrt.vehicle_radius_m),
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
    leg.reserve(n + 1);
    if (c.kind == PlannerKind::kFrontier) {
      frontier_label.resize(volume.cellCount());
      frontier_queue.reserve(1 << 16);
      clusters.reserve(1 << 12);
      frontier_done.reserve(1024);
    }
  }

  /// RH-NBV's branch gain: Gain(n) = Gain(parent) + Visible(n)·exp(−λ·c(n)), c the path
  /// length from the root (Bircher et al. 2016); the best node of the tree.
  std::uint32_t selectRhNbv() {
    const auto nodes = tree->nodes();
    std::uint32_t best = kNoParent;
    double best_gain = 0.0;
    for (const std::uint32_t i : order) {
      if (i == 0) {
        branch_gain[0] = 0.0;
        continue;
      }
      const TreeNode& n = nodes[i];
      if (!evaluated[i] || !evaluated[n.parent]) {
        evaluated[i] = 0;
        continue;
      }
      branch_gain[i] = branch_gain[n.parent] + gains[i].visible * std::exp(-config.rhnbv.lambda * n.cost_m);
      branch_terms[i] = {};
      if (branch_gain[i] > best_gain) {
        best_gain = branch_gain[i];
        best = i;
      }
    }
    return best;
  }

  /// Frontier selection (Yoder & Scherer 2016): the tree node that reaches a large-enough
  /// frontier cluster at least cost, cost = path length + distance beyond the view
  /// distance to the cluster's centroid. `face_yaw` gets the yaw towards that cluster.
  ///
  /// A cluster chosen again by a plan from (nearly) the same place, after the previous
  /// plan already turned the camera to it, and still there, cannot be cleared from where
  /// the tree reaches (its unknown side is hidden, e.g. behind furniture or in a wall):
  /// it is set aside (`frontier_done`, bounded) and never chosen again. Without this the
  /// planner would look at that cluster forever and never fly.
  std::uint32_t selectFrontier(double& face_yaw, const Eigen::Vector3d& vehicle_W) {
    const auto nodes = tree->nodes();
    std::uint32_t best = kNoParent;
    double best_cost = INFINITY;
    const Cluster* chosen = nullptr;
    const auto setAside = [&](const Eigen::Vector3d& c) {
      for (const Eigen::Vector3d& d : frontier_done) {
        if ((d - c).norm() < kFrontierSameM) return true;
      }
      return false;
    };
    frontier_eligible = 0;
    // Views of a cluster are the tree nodes within view distance of it, at the cost of the
    // path there (Yoder & Scherer). Only when no node sees any cluster does the vehicle
    // head for the nearest one: cost = the distance still to cover, path length only
    // breaking ties — with path and remaining distance traded one to one, turning in place
    // would always tie and the vehicle would never leave its start.
    bool any_view = false;
    for (const Cluster& c : clusters) {
      if (c.size < static_cast<std::size_t>(config.frontier.min_cluster_voxels) || setAside(c.centroid_W)) continue;
      for (std::size_t i = 1; i < nodes.size() && !any_view; ++i) {
        any_view = (nodes[i].viewpoint.p_W - c.centroid_W).norm() <= config.frontier.view_distance_m;
      }
    }
    for (const Cluster& c : clusters) {
      if (c.size < static_cast<std::size_t>(config.frontier.min_cluster_voxels) || setAside(c.centroid_W)) continue;
      ++frontier_eligible;
      for (std::size_t i = 1; i < nodes.size(); ++i) {
        const double dist = (nodes[i].viewpoint.p_W - c.centroid_W).norm();
        const bool sees = dist <= config.frontier.view_distance_m;
        if (any_view && !sees) continue;
        const double cost = any_view ? nodes[i].cost_m : (dist - config.frontier.view_distance_m) + 1e-3 * nodes[i].cost_m;
        if (cost < best_cost) {
          best_cost = cost;
          best = static_cast<std::uint32_t>(i);
          const Eigen::Vector3d d = c.centroid_W - nodes[i].viewpoint.p_W;
          face_yaw = std::atan2(d.y(), d.x());
          chosen = &c;
        }
      }
    }
    if (chosen != nullptr) {
      const bool again = (chosen->centroid_W - last_frontier_W).norm() < kFrontierSameM;
      const bool stayed = (vehicle_W - last_frontier_from_W).norm() < kFrontierSameM;
      if (again && stayed) {
        if (frontier_done.size() < frontier_done.capacity()) frontier_done.push_back(chosen->centroid_W);
        ++stats.frontiers_set_aside;
      }
      last_frontier_W = chosen->centroid_W;
      last_frontier_from_W = vehicle_W;
    }
    if (best != kNoParent) branch_gain[best] = 1.0 / (1.0 + std::max(0.0, best_cost));
    return best;
  }

  /// Frontier clusters of the flight volume: observed FREE cells with an UNKNOWN face
  /// neighbour, grouped by 26-connectivity. Returns how many are large enough.
  std::size_t findFrontiers() {
    constexpr std::uint32_t kNone = 0xFFFFFFFFu, kFrontier = 0xFFFFFFFEu;
    std::fill(frontier_label.begin(), frontier_label.end(), kNone);
    clusters.clear();
    frontier_free_cells = 0;
    const Eigen::Vector3i lo = volume.minKey();
    const auto toKey = [&](const std::array<double, 3>& p, int k) {
      return static_cast<int>(std::floor(p[static_cast<std::size_t>(k)] / voxel_size));
    };
    const mapping::GridIndex a{toKey(config.bounds.min_m, 0), toKey(config.bounds.min_m, 1), toKey(config.bounds.min_m, 2)};
    const mapping::GridIndex b{toKey(config.bounds.max_m, 0), toKey(config.bounds.max_m, 1), toKey(config.bounds.max_m, 2)};
    const auto state = [&](int x, int y, int z) {
      const mapping::GridIndex v{x, y, z};
      return volume.contains(v) ? PlanningVolume::stateOf(volume.cell(volume.index(v))) : mapping::VoxelState::kUnknown;
    };
    for (int z = a.z; z <= b.z; ++z)
      for (int y = a.y; y <= b.y; ++y)
        for (int x = a.x; x <= b.x; ++x) {
          if (state(x, y, z) != mapping::VoxelState::kFree) continue;
          ++frontier_free_cells;
          const bool frontier = state(x + 1, y, z) == mapping::VoxelState::kUnknown ||
                                state(x - 1, y, z) == mapping::VoxelState::kUnknown ||
                                state(x, y + 1, z) == mapping::VoxelState::kUnknown ||
                                state(x, y - 1, z) == mapping::VoxelState::kUnknown ||
                                state(x, y, z + 1) == mapping::VoxelState::kUnknown ||
                                state(x, y, z - 1) == mapping::VoxelState::kUnknown;
          if (frontier) frontier_label[volume.index({x, y, z})] = kFrontier;
        }
    std::size_t large = 0;
    for (int z = a.z; z <= b.z; ++z)
      for (int y = a.y; y <= b.y; ++y)
        for (int x = a.x; x <= b.x; ++x) {
          const std::size_t seed = volume.index({x, y, z});
          if (frontier_label[seed] != kFrontier || clusters.size() == clusters.capacity()) continue;
          const auto id = static_cast<std::uint32_t>(clusters.size());
          const double extent_voxels = config.frontier.max_cluster_extent_m / voxel_size;
          const int extent2 = static_cast<int>(extent_voxels * extent_voxels);
          Cluster cluster;
          frontier_queue.clear();
          frontier_queue.push_back(static_cast<std::uint32_t>(seed));
          frontier_label[seed] = id;
          for (std::size_t head = 0; head < frontier_queue.size(); ++head) {
            const mapping::GridIndex v = volume.keyOf(frontier_queue[head]);
            cluster.centroid_W += Eigen::Vector3d(v.x + 0.5, v.y + 0.5, v.z + 0.5) * voxel_size;
            ++cluster.size;
            for (int dz = -1; dz <= 1; ++dz)
              for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx) {
                  const mapping::GridIndex nb{v.x + dx, v.y + dy, v.z + dz};
                  if (!volume.contains(nb)) continue;
                  // Clusters stay compact (within max_cluster_extent_m of their seed): the
                  // frontier around an explored region is one connected shell, whose
                  // centroid lies in the explored space and is no place to look at.
                  const int ex = nb.x - x, ey = nb.y - y, ez = nb.z - z;
                  if (ex * ex + ey * ey + ez * ez > extent2) continue;
                  const std::size_t j = volume.index(nb);
                  if (frontier_label[j] != kFrontier) continue;
                  frontier_label[j] = id;
                  if (frontier_queue.size() < frontier_queue.capacity()) frontier_queue.push_back(static_cast<std::uint32_t>(j));
                }
          }
          cluster.centroid_W /= static_cast<double>(cluster.size);
          if (cluster.size >= static_cast<std::size_t>(config.frontier.min_cluster_voxels)) ++large;
          clusters.push_back(cluster);
        }
    (void)lo;
    return large;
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
      // δ of eq. 7, guarded: an edge costs at least the distance that could be flown in
      // the time its turn takes (|Δψ|·v_max/ψ̇_max), so a turn in place is not free, and
      // at least min_edge_m.
      const double turn_m = std::fabs(wrapAngle(n.viewpoint.yaw_rad - nodes[n.parent].viewpoint.yaw_rad)) *
                            config.limits.max_velocity_mps / config.limits.max_yaw_rate_radps;
      const double delta = std::max(n.edge_m, turn_m);
      const double term = search ? g.visible * edgeFactor(config.gain.lambda_o, delta, config.gain.min_edge_m)
                                 : g.semantic.total() * edgeFactor(config.gain.lambda_l, delta, config.gain.min_edge_m);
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
  PlanningVolume volume;
  TargetDistanceField distance;
  ClearanceMap clearance;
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
  std::vector<Viewpoint> leg;  ///< measured pose, then the nodes flown this plan
  // Frontier planner scratch: cluster label per flight-volume cell, BFS queue, clusters.
  struct Cluster {
    Eigen::Vector3d centroid_W = Eigen::Vector3d::Zero();
    std::size_t size = 0;
  };
  std::vector<std::uint32_t> frontier_label;
  std::vector<std::uint32_t> frontier_queue;
  std::vector<Cluster> clusters;
  std::vector<Eigen::Vector3d> frontier_done;  ///< clusters set aside (see selectFrontier)
  Eigen::Vector3d last_frontier_W = Eigen::Vector3d::Constant(1e9);
  Eigen::Vector3d last_frontier_from_W = Eigen::Vector3d::Constant(1e9);  ///< where that plan started
  std::size_t frontier_eligible = 0;  ///< large clusters not set aside, at the last selection
  std::size_t frontier_free_cells = 0;  ///< observed FREE cells of the flight volume, last search
  std::size_t field_voxels = 0;  ///< |L_tgt| when the distance field was last built
  bool has_snapshot = false;
  ClassId snapshot_target = kBackgroundClass;
  double snapshot_s = 0.0;
  PlanResult result;
  PlannerStats stats;
};

NbvPlanner::NbvPlanner(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
NbvPlanner::~NbvPlanner() = default;

Result<std::unique_ptr<NbvPlanner>> NbvPlanner::create(const PlanningConfig& config,
                                                                       const CameraConfig& camera, double voxel_size_m,
                                                                       std::span<const ClassId> targets,
                                                                       const Clock& clock) {
  if (targets.empty()) return Err{Status(StatusCode::kInvalidArgument, "the planner needs at least one target")};
  if (!(voxel_size_m > 0.0)) return Err{Status(StatusCode::kInvalidArgument, "voxel size must be positive")};
  RrtConfig rrt = config.rrt;
  if (config.kind == PlannerKind::kRhNbv) rrt.rewire = false;  // RH-NBV grows a plain RRT
  auto tree = ViewpointTree::create(rrt, config.bounds);
  if (!tree) return Err{tree.error()};
  auto impl = std::make_unique<Impl>(config, camera, voxel_size_m, targets, clock, std::move(tree).value());
  return std::unique_ptr<NbvPlanner>(new NbvPlanner(std::move(impl)));
}

const PlanResult& NbvPlanner::last() const noexcept { return impl_->result; }
const PlannerStats& NbvPlanner::stats() const noexcept { return impl_->stats; }
const AdaptiveStrategy& NbvPlanner::strategy() const noexcept { return impl_->strategy; }
std::span<const Eigen::Vector3i> NbvPlanner::targetVoxels() const noexcept { return impl_->target_list.voxels(); }

void NbvPlanner::snapshot(const mapping::SemanticTsdfMap& map) noexcept {
  Impl& m = *impl_;
  const TimePoint t = m.clock.now();
  const ClassId target = m.targets[std::min(m.strategy.targetIndex(), m.targets.size() - 1)];
  m.candidates.clear();
  const auto min_conf = static_cast<float>(m.config.termination.min_label_confidence);
  map.forEachVoxelOfClass(target, min_conf, [&](const mapping::GridIndex& v, const mapping::TsdfVoxel& tsdf,
                                                 const mapping::LabelVoxel&) {
    if (m.candidates.size() < m.candidates.capacity() && map.stateOf(tsdf) == mapping::VoxelState::kOccupied) {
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
    current.p_W[a] = std::clamp(current.p_W[a], m.config.bounds.min_m[i] + 1e-3, m.config.bounds.max_m[i] - 1e-3);
  }
  double recovery_m = (current.p_W - measured.p_W).norm();
  double recovery_floor_m = -1.0;  ///< clearance the recovery stretch keeps (−1: any)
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

  r.timings.snapshot_s = m.snapshot_s;
  if (m.strategy.mode() == Mode::kDone) {
    r.mode = Mode::kDone;
    ++m.stats.holds;
    return r;
  }
  const ClassId target = m.targets[std::min(m.strategy.targetIndex(), m.targets.size() - 1)];
  if (!m.has_snapshot || m.snapshot_target != target) {
    // No snapshot yet, or it was taken for the previous target (the plan before switched):
    // hold until the next snapshot.
    r.status = {StatusCode::kUnavailable, "no map snapshot for the current target"};
    r.mode = m.strategy.mode();
    ++m.stats.holds;
    r.timings.total_s = m.elapsed(t0);
    return r;
  }

  // 1. L_tgt and K.
  TimePoint t = m.clock.now();
  if (m.strategy.shouldClearTargetList()) m.target_list.clear();
  const std::size_t before = m.target_list.size();
  const std::size_t size = m.target_list.update(m.candidates);
  const PlannerKind kind = m.config.kind;
  // Only S-NBV switches on L_tgt; the baselines explore (K = 1 throughout).
  const bool search = kind == PlannerKind::kSnbv ? m.strategy.beginPlan(size) : true;
  r.event = kind == PlannerKind::kSnbv ? m.strategy.lastBeginEvent() : StrategyEvent::kNone;
  if (size != before) {
    // d is rebuilt (an exact transform over the volume, tens of ms) when L_tgt lost a voxel
    // the field was built from, grew by more than 10 % since, or gained a voxel farther
    // than one 26-neighbour step (√3 voxels) from it. Otherwise the field of the previous
    // list is kept: then d is never smaller than the exact distance and at most √3 voxels
    // (0.17 m at 0.10 m) larger, since every new voxel lies that close to an old one.
    bool rebuild = m.field_voxels == 0 || size < m.field_voxels || size * 10 > m.field_voxels * 11;
    if (!rebuild) {
      std::size_t kept = 0;
      for (const VoxelKey& v : m.target_list.voxels()) {
        const float d2 = m.distance.distance2Voxels(v);
        if (d2 < 0.0f || d2 > 3.0f) {
          rebuild = true;
          break;
        }
        kept += d2 == 0.0f ? 1 : 0;
      }
      rebuild = rebuild || kept < m.field_voxels;
    }
    if (rebuild) {
      m.distance.rebuild(m.target_list.voxels());
      m.field_voxels = size;
      ++m.stats.distance_rebuilds;
    }
  }
  r.target_voxels = size;
  r.timings.targets_s = m.elapsed(t);

  // 2. Free space and the tree.
  t = m.clock.now();
  // The body's own space counts as free: radius plus two voxels, so the start is safe.
  m.clearance.rebuild(m.volume, current.p_W, m.config.rrt.vehicle_radius_m + 2.0 * m.voxel_size);
  if (!m.clearance.isSafe(current.p_W)) {
    // Closer to an obstacle than the clearance (the vehicle drifted, or a surface was
    // mapped next to it): grow from the nearest safe point within kEscapeRadius_m,
    // reached by a straight stretch that never comes closer to anything than the vehicle
    // is now. Otherwise the tree could not grow and the vehicle would hold there forever.
    const double c0 = m.clearance.clearance_m(current.p_W);
    const double floor_m = c0 - 0.5 * m.voxel_size;
    const int k = static_cast<int>(std::ceil(kEscapeRadius_m / m.voxel_size));
    double best_d = INFINITY;
    Eigen::Vector3d best_p = current.p_W;
    for (int dz = -k; dz <= k; ++dz)
      for (int dy = -k; dy <= k; ++dy)
        for (int dx = -k; dx <= k; ++dx) {
          const Eigen::Vector3d p = current.p_W + Eigen::Vector3d(dx, dy, dz) * m.voxel_size;
          const double d = (p - current.p_W).norm();
          if (d > kEscapeRadius_m || d >= best_d || !m.clearance.isSafe(p)) continue;
          bool keeps = true;
          const int n = static_cast<int>(std::ceil(d / (0.5 * m.voxel_size)));
          for (int j = 1; keeps && j < n; ++j) {
            keeps = m.clearance.clearance_m(current.p_W + (p - current.p_W) * (static_cast<double>(j) / n)) >= floor_m;
          }
          if (!keeps) continue;
          best_d = d;
          best_p = p;
        }
    if (std::isfinite(best_d)) {
      current.p_W = best_p;
      recovery_m = (current.p_W - measured.p_W).norm();
      recovery_floor_m = floor_m;
      ++m.stats.escapes;
    }
  }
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
  GainContext ctx{&m.volume, target, &m.distance, !search, /*skip_free_start=*/true};
  // The explored space V: the flight volume grown by a margin (its walls, floor and
  // ceiling), outside which UNKNOWN is never to be seen. Search plans use Visible only
  // (count_margin_m), acquisition plans Semantic only (s_unknown_margin_m, when set).
  const double margin_m = !search && m.config.gain.s_unknown_margin_m >= 0.0 ? m.config.gain.s_unknown_margin_m
                                                                             : m.config.gain.count_margin_m;
  if (margin_m >= 0.0) {
    const auto key = [&](double v_m, double grow_m) { return static_cast<int>(std::floor((v_m + grow_m) / m.voxel_size)); };
    const double g = margin_m;
    const auto& b = m.config.bounds;
    ctx.count_min = {key(b.min_m[0], -g), key(b.min_m[1], -g), key(b.min_m[2], -g)};
    ctx.count_max = {key(b.max_m[0], g), key(b.max_m[1], g), key(b.max_m[2], g)};
  }
  std::fill(m.evaluated.begin(), m.evaluated.end(), std::uint8_t{0});
  m.evaluated[0] = 1;
  for (std::size_t i = 1; i < nodes.size(); ++i) {
    if (kind == PlannerKind::kFrontier) {  // the frontier planner scores no views
      m.evaluated[i] = 1;
      continue;
    }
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
  std::uint32_t best = kNoParent;
  bool used_search = search;
  double face_yaw = NAN;  // frontier: the goal looks at the chosen cluster
  if (kind == PlannerKind::kSnbv) {
    best = m.select(search);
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
    r.target_index = m.strategy.targetIndex();
  } else if (kind == PlannerKind::kRhNbv) {
    best = m.selectRhNbv();
    r.mode = Mode::kSearch;
    if (best == kNoParent || m.branch_gain[best] <= m.config.rhnbv.gain_zero) {
      if (grown.isOk() && r.evaluated_nodes + 1 == nodes.size()) r.mode = Mode::kDone;  // nothing left to see
      best = kNoParent;
    }
  } else {
    r.frontier_clusters = m.findFrontiers();
    best = m.selectFrontier(face_yaw, current.p_W);
    // Done when no large cluster is left that has not been set aside, in a volume with
    // observed free space (before the first frames there is none: not the end of it).
    r.mode = m.frontier_free_cells > 0 && m.frontier_eligible == 0 && grown.isOk() ? Mode::kDone : Mode::kSearch;
  }
  r.search_mode = used_search;
  r.timings.selection_s = m.elapsed(t);

  // 5. Receding horizon: fly b_1 (.. b_k), keep the rest of the branch for the next tree.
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
    // How much of the branch is flown before the next plan: S-NBV flies b_1, b_2, … until
    // the path flown reaches rrt.execute_m (b_1 at least); RH-NBV only b_1 (its first
    // edge); the frontier planner the whole path to the chosen view (Yoder & Scherer).
    std::size_t last = 1;
    if (kind == PlannerKind::kFrontier) {
      last = len - 1;
    } else if (kind == PlannerKind::kSnbv) {
      while (last + 1 < len && nodes[m.path[last]].cost_m < m.config.rrt.execute_m) ++last;
    }
    last = std::min(last, Trajectory::kMaxViewpoints - 1);
    r.goal = nodes[m.path[last]].viewpoint;
    if (!std::isnan(face_yaw)) r.goal.yaw_rad = face_yaw;
    for (std::size_t i = last + 1; i < len; ++i) m.seed_branch.push_back(nodes[m.path[i]].viewpoint);
    m.leg.clear();
    m.leg.push_back(measured);
    for (std::size_t i = 1; i < last; ++i) m.leg.push_back(nodes[m.path[i]].viewpoint);
    m.leg.push_back(r.goal);
    const std::span<const Viewpoint> leg(m.leg);
    LimitsConfig planned = m.config.limits;
    planned.max_velocity_mps *= planned.tracking_margin;
    planned.max_acceleration_mps2 *= planned.tracking_margin;
    planned.max_yaw_rate_radps *= planned.tracking_margin;
    // The leg starts at the measured pose: the stretch back into the flight volume (within
    // recovery_m of it, space the body occupies now) needs no clearance check.
    const Status built = r.trajectory.build(
        leg, planned,
        [&](const Eigen::Vector3d& p) {
          return m.clearance.isSafe(p) || (recovery_m > 0.0 && (p - measured.p_W).norm() <= recovery_m + 0.5 * m.voxel_size &&
                                           m.clearance.clearance_m(p) >= recovery_floor_m);
        },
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
