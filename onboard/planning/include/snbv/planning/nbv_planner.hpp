#pragma once
/// The next-best-view planners on one set of parts (config `kind`):
///  - kSnbv: the semantic-aware NBV planner of the paper (§3.3, Algorithm 1);
///  - kRhNbv: RH-NBV (Bircher et al. 2016), the paper's first baseline;
///  - kFrontier: frontier-based exploration (Yoder & Scherer 2016), the second.
/// The baselines use the same maps, tree, free space and trajectory; they differ only in
/// how a view is scored and chosen, as in their papers: one policy per kind
/// (src/snbv_policy.cpp, rhnbv_policy.cpp, frontier_policy.cpp) behind one pipeline. One
/// planning iteration per plan() call on the planner thread, for kSnbv:
///   1. maintain L_tgt (TargetList) from the map's confident, OCCUPIED target-class voxels;
///      Algorithm 1 sets K (AdaptiveStrategy::beginPlan);
///   2. grow the RRT* of viewpoints from the current pose in observed free space, reseeded
///      with the rest of the previous best branch (ViewpointTree, ClearanceMap);
///   3. evaluate Visible and Semantic at every node (GainEvaluator), parents first, each
///      at the heading of largest own gain reachable on its edge (yaw.choose);
///   4. pick the branch of largest eq.-7 gain; feed its S terms to the termination
///      criterion (AdaptiveStrategy::endPlan), re-pick if K changed;
///   5. receding horizon: a trajectory to the branch's first node b_1 within the limits.
/// RH-NBV skips 1 and scores branches by Σ Visible·exp(−λ·path length) on a plain RRT;
/// frontier skips 1 and 3 and flies towards the nearest view of a frontier cluster.
/// Anytime: `deadline` bounds the iteration; past it the best answer so far is returned
/// and the overrun counted. Allocations: OMPL's nearest-neighbour structure while the
/// tree grows (bounded by rrt.max_nodes); everything else is sized at creation.

#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "snbv/common/clock.hpp"
#include "snbv/common/status.hpp"
#include "snbv/mapping/map.hpp"
#include "snbv/perception/config.hpp"
#include "snbv/planning/adaptive_strategy.hpp"
#include "snbv/planning/config.hpp"
#include "snbv/planning/gain.hpp"
#include "snbv/planning/trajectory.hpp"

namespace snbv::planning {

struct PlanTimings {
  double snapshot_s = 0.0;   ///< the snapshot this plan used (map → PlanningVolume, candidates)
  double targets_s = 0.0;    ///< L_tgt maintenance + distance field
  double clearance_s = 0.0;  ///< free-space field
  double tree_s = 0.0;
  double gains_s = 0.0;     ///< every view's gains, its heading choice included
  double headings_s = 0.0;  ///< of gains_s: the heading choice on the ray panorama
  double selection_s = 0.0;
  double trajectory_s = 0.0;
  double total_s = 0.0;
};

struct PlanResult {
  Status status;                 ///< kUnavailable: no informative reachable view (hold)
  Mode mode = Mode::kSearch;     ///< after this plan
  bool search_mode = true;       ///< K used for the chosen branch
  std::size_t target_index = 0;  ///< k of the target being pursued (after this plan)
  StrategyEvent event = StrategyEvent::kNone;
  Viewpoint goal;            ///< last node flown of the best branch (b_1 unless rrt.execute_m > 0)
  double best_gain = 0.0;    ///< eq. 7 of the best branch
  SemanticTerms best_terms;  ///< its S_unknown, S_refine, S_surround
  std::size_t tree_nodes = 0;
  std::size_t evaluated_nodes = 0;    ///< views whose gains were computed
  std::size_t target_voxels = 0;      ///< |L_tgt| (tracked by every planner, used by S-NBV)
  std::size_t frontier_clusters = 0;  ///< frontier planner: clusters large enough to visit
  bool overrun = false;               ///< the deadline passed during this plan
  PlanTimings timings;
  Trajectory trajectory;  ///< current pose → b_1 → … → goal (empty when holding)
};

struct PlannerStats {
  std::uint64_t plans = 0;
  std::uint64_t overruns = 0;
  std::uint64_t holds = 0;                ///< plans that found nothing worth flying to
  std::uint64_t distance_rebuilds = 0;    ///< exact rebuilds of d (the field of L_tgt)
  std::uint64_t frontiers_set_aside = 0;  ///< frontier planner: clusters that could not be cleared
  std::uint64_t escapes =
      0;  ///< plans that started from a nearby safe point (start too close to an obstacle)
};

class NbvPlanner {
 public:
  /// `targets`: COCO classes to acquire, in order (at least one). `clock` times the plan.
  [[nodiscard]] static Result<std::unique_ptr<NbvPlanner>> create(const PlanningConfig& config,
                                                                  const CameraConfig& camera,
                                                                  double voxel_size_m,
                                                                  std::span<const ClassId> targets,
                                                                  const Clock& clock);
  ~NbvPlanner();
  /// Bytes of the grids create() sizes from the flight volume (config.bounds grown by the
  /// camera's range): the PlanningVolume, the target distance field over it, the gain
  /// evaluator's seen bits, the frontier labels (kFrontier), the clearance cache. The
  /// per-node arrays and OMPL's tree are not counted (bounded by rrt.max_nodes, small).
  /// For a memory check before create(); a double, so that no volume can overflow it.
  [[nodiscard]] static double gridBytes(const PlanningConfig& config, const CameraConfig& camera,
                                        double voxel_size_m) noexcept;

  /// Copies what the next plan needs from the map: the PlanningVolume (state, class
  /// flags, target weights) and L_tgt's candidates (confident OCCUPIED target-class
  /// voxels). The only part of planning that reads the map: the caller keeps the map
  /// still during this call only (the service holds the map lock here, then plans
  /// outside it). O(volume cells) + O(target voxels), ~10 ms for a 10 × 10 m room with
  /// the ray margin at 0.1 m. Allocation-free. Same thread as plan().
  void snapshot(const mapping::SemanticTsdfMap& map) noexcept;

  /// One planning iteration (see above) on the last snapshot; never reads the map.
  /// Without a snapshot for the current target (none yet, or taken before the target
  /// changed): kUnavailable and a hold.
  const PlanResult& plan(const Viewpoint& current, Deadline deadline) noexcept;

  /// snapshot(map) then plan(current, deadline): for callers that own the map (lockstep SIL).
  const PlanResult& plan(const mapping::SemanticTsdfMap& map, const Viewpoint& current,
                         Deadline deadline) noexcept;

  [[nodiscard]] const PlanResult& last() const noexcept;
  [[nodiscard]] const PlannerStats& stats() const noexcept;
  [[nodiscard]] const AdaptiveStrategy& strategy() const noexcept;
  /// L_tgt as it stands (voxel keys).
  [[nodiscard]] std::span<const Eigen::Vector3i> targetVoxels() const noexcept;

 private:
  struct Impl;
  explicit NbvPlanner(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace snbv::planning
