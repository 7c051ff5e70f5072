#pragma once
/// What one planner kind decides behind NbvPlanner's shared pipeline (snapshot, L_tgt,
/// free space, tree, gains, trajectory): which branch to choose, how much of it to fly,
/// when the mission is done, and whether its views are scored and choose their heading.
/// One file per kind: snbv_policy.cpp (the paper's Algorithm 1 and eq. 7),
/// rhnbv_policy.cpp (Bircher et al. 2016), frontier_policy.cpp (Yoder & Scherer 2016).
/// Inside the planning module only. Planner thread; allocation-free per plan.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>

#include "snbv/planning/adaptive_strategy.hpp"
#include "snbv/planning/config.hpp"
#include "snbv/planning/gain.hpp"
#include "snbv/planning/nbv_planner.hpp"
#include "snbv/planning/planning_volume.hpp"
#include "snbv/planning/viewpoint_tree.hpp"

namespace snbv::planning {

/// The plan so far, as the pipeline hands it to the policy's choice.
struct PlanState {
  const PlanningConfig& config;
  std::span<const TreeNode> nodes;
  std::span<const NodeGain> gains;    ///< per node, where evaluated
  std::span<std::uint8_t> evaluated;  ///< 1: the node's gains were computed (cleared for unusable branches)
  std::span<const std::uint32_t> order;   ///< every node, parents before children
  std::span<double> branch_gain;          ///< written by the choice: the policy's branch gain to each node
  std::span<SemanticTerms> branch_terms;  ///< written by S-NBV's choice: S terms summed along the branch
  Eigen::Vector3d vehicle_W = Eigen::Vector3d::Zero();  ///< where the tree grew from
  bool tree_complete = false;                           ///< the tree grew without error
  std::size_t evaluated_nodes = 0;                      ///< views whose gains were computed
};

/// The policy's answer for one plan.
struct Selection {
  std::uint32_t best = kNoParent;              ///< the node whose branch is flown; kNoParent: hold
  Mode mode = Mode::kSearch;                   ///< after this plan
  bool search = true;                          ///< K of the chosen branch
  StrategyEvent event = StrategyEvent::kNone;  ///< raised by the choice (termination)
  double goal_yaw_rad = NAN;  ///< the goal's yaw when the policy sets it (frontier), else NaN
  std::size_t frontier_clusters = 0;
};

class PlannerPolicy {
 public:
  virtual ~PlannerPolicy() = default;

  /// The tree this planner grows from the configured one.
  [[nodiscard]] virtual RrtConfig treeConfig(const RrtConfig& rrt) const noexcept { return rrt; }
  /// Mode and target before the plan (kDone: the pipeline holds without planning).
  [[nodiscard]] virtual Mode mode() const noexcept { return Mode::kSearch; }
  [[nodiscard]] virtual std::size_t targetIndex() const noexcept { return 0; }
  /// Step 1, before L_tgt is maintained: true once after a target was acquired.
  [[nodiscard]] virtual bool clearTargetList() noexcept { return false; }
  /// Step 1, after: K for this plan (true = search) given |L_tgt|, and the event it raised.
  [[nodiscard]] virtual bool beginPlan(std::size_t target_voxels, StrategyEvent& event) noexcept {
    (void)target_voxels;
    event = StrategyEvent::kNone;
    return true;
  }
  /// Step 3: are views scored at all, and does each choose its heading (yaw.choose)?
  [[nodiscard]] virtual bool scoresViews() const noexcept { return true; }
  [[nodiscard]] virtual bool choosesHeadings() const noexcept { return false; }
  /// Step 4: the branch to fly, with K = `search` for this plan.
  [[nodiscard]] virtual Selection select(PlanState& state, bool search) noexcept = 0;
  /// Step 5: the index in `path` (the chosen branch, root first, `path.size()` ≥ 2) of the
  /// last node flown before the next plan; the rest seeds the next tree.
  [[nodiscard]] virtual std::size_t lastFlown(std::span<const std::uint32_t> path,
                                              std::span<const TreeNode> nodes, bool search) const noexcept {
    (void)path, (void)nodes, (void)search;
    return 1;
  }
};

/// S-NBV: Algorithm 1 on `strategy` (which the planner owns), eq. 7 branches.
[[nodiscard]] std::unique_ptr<PlannerPolicy> makeSnbvPolicy(const PlanningConfig& config,
                                                            AdaptiveStrategy& strategy);
/// RH-NBV: a plain RRT, Σ Visible·exp(−λ·path length), first edge flown.
[[nodiscard]] std::unique_ptr<PlannerPolicy> makeRhNbvPolicy(const PlanningConfig& config);
/// Frontier: the nearest view of a large-enough frontier cluster of `volume`, the whole
/// path to it flown; clusters that cannot be cleared are counted in `stats`.
[[nodiscard]] std::unique_ptr<PlannerPolicy> makeFrontierPolicy(const PlanningConfig& config,
                                                                double voxel_size_m,
                                                                const PlanningVolume& volume,
                                                                PlannerStats& stats);

}  // namespace snbv::planning
