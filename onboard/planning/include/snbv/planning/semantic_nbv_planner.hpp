#pragma once
/// The semantic-aware NBV planner (paper §3.3, Algorithm 1), one planning iteration per
/// plan() call on the planner thread:
///   1. maintain L_tgt (TargetList) from the map's confident, OCCUPIED target-class voxels;
///      Algorithm 1 sets K (AdaptiveStrategy::beginPlan);
///   2. grow the RRT* of viewpoints from the current pose in observed free space, reseeded
///      with the rest of the previous best branch (ViewpointTree, ClearanceMap);
///   3. evaluate Visible and Semantic at every node (GainEvaluator);
///   4. pick the branch of largest eq.-7 gain; feed its S terms to the termination
///      criterion (AdaptiveStrategy::endPlan), re-pick if K changed;
///   5. receding horizon: a trajectory to the branch's first node b_1 within the limits.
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
  double targets_s = 0.0;     ///< L_tgt maintenance + distance field
  double clearance_s = 0.0;   ///< free-space field
  double tree_s = 0.0;
  double gains_s = 0.0;
  double selection_s = 0.0;
  double trajectory_s = 0.0;
  double total_s = 0.0;
};

struct PlanResult {
  Status status;                   ///< kUnavailable: no informative reachable view (hold)
  Mode mode = Mode::kSearch;       ///< after this plan
  bool search_mode = true;         ///< K used for the chosen branch
  std::size_t target_index = 0;    ///< k of the target being pursued (after this plan)
  StrategyEvent event = StrategyEvent::kNone;
  Viewpoint goal;                  ///< b_1 of the best branch
  double best_gain = 0.0;          ///< eq. 7 of the best branch
  SemanticTerms best_terms;        ///< its S_unknown, S_refine, S_surround
  std::size_t tree_nodes = 0;
  std::size_t evaluated_nodes = 0; ///< views whose gains were computed
  std::size_t target_voxels = 0;   ///< |L_tgt|
  bool overrun = false;            ///< the deadline passed during this plan
  PlanTimings timings;
  Trajectory trajectory;           ///< current pose → goal (empty when holding)
};

struct PlannerStats {
  std::uint64_t plans = 0;
  std::uint64_t overruns = 0;
  std::uint64_t holds = 0;  ///< plans that found nothing worth flying to
};

class SemanticNbvPlanner {
 public:
  /// `targets`: COCO classes to acquire, in order (at least one). `clock` times the plan.
  [[nodiscard]] static Result<std::unique_ptr<SemanticNbvPlanner>> create(
      const PlanningConfig& config, const CameraConfig& camera, double voxel_size_m,
      std::span<const ClassId> targets, const Clock& clock);
  ~SemanticNbvPlanner();

  /// One planning iteration (see above). The map must not change during the call.
  const PlanResult& plan(const mapping::SemanticTsdfMap& map, const Viewpoint& current, Deadline deadline) noexcept;

  [[nodiscard]] const PlanResult& last() const noexcept;
  [[nodiscard]] const PlannerStats& stats() const noexcept;
  [[nodiscard]] const AdaptiveStrategy& strategy() const noexcept;
  /// L_tgt as it stands (voxel keys).
  [[nodiscard]] std::span<const Eigen::Vector3i> targetVoxels() const noexcept;

 private:
  struct Impl;
  explicit SemanticNbvPlanner(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace snbv::planning
