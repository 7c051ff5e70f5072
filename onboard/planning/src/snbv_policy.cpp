// S-NBV, the paper's planner (§3.3): Algorithm 1 switches K between search and
// acquisition and ends each target's acquisition; the branch of largest eq.-7 gain is
// chosen and flown node by node up to rrt.execute_m of path.

#include <cmath>

#include "planner_policy.hpp"

namespace snbv::planning {

namespace {

class SnbvPolicy final : public PlannerPolicy {
 public:
  SnbvPolicy(const PlanningConfig& config, AdaptiveStrategy& strategy)
      : config_(config), strategy_(strategy) {}

  Mode mode() const noexcept override { return strategy_.mode(); }
  std::size_t targetIndex() const noexcept override { return strategy_.targetIndex(); }
  bool clearTargetList() noexcept override { return strategy_.shouldClearTargetList(); }
  bool beginPlan(std::size_t target_voxels, StrategyEvent& event) noexcept override {
    const bool search = strategy_.beginPlan(target_voxels);
    event = strategy_.lastBeginEvent();
    return search;
  }
  bool choosesHeadings() const noexcept override { return config_.yaw.choose; }

  // The best branch for K = search; its S terms go to the termination criterion, and the
  // branch is chosen again when that changed K.
  Selection select(PlanState& s, bool search) noexcept override {
    Selection out;
    out.search = search;
    out.best = bestBranch(s, search);
    if (out.best != kNoParent) {
      out.event = strategy_.endPlan(s.branch_terms[out.best]);
      if (strategy_.mode() == Mode::kDone) {
        out.best = kNoParent;
      } else if (strategy_.searchMode() != search) {
        out.search = strategy_.searchMode();
        out.best = bestBranch(s, out.search);
      }
    }
    out.mode = strategy_.mode();
    return out;
  }

  // b_1, b_2, … until the path flown reaches rrt.execute_m (execute_search_m in search;
  // b_1 at least).
  std::size_t lastFlown(std::span<const std::uint32_t> path, std::span<const TreeNode> nodes,
                        bool search) const noexcept override {
    const RrtConfig& rrt = config_.rrt;
    const double horizon_m = search && rrt.execute_search_m >= 0.0 ? rrt.execute_search_m : rrt.execute_m;
    std::size_t last = 1;
    while (last + 1 < path.size() && nodes[path[last]].cost_m < horizon_m) ++last;
    return last;
  }

 private:
  /// Eq. 7 accumulated down the tree for every node whose ancestors were all evaluated;
  /// returns the best node (kNoParent if none has positive gain).
  std::uint32_t bestBranch(PlanState& s, bool search) const noexcept {
    const GainConfig& g = config_.gain;
    const LimitsConfig& limits = config_.limits;
    std::uint32_t best = kNoParent;
    double best_gain = 0.0;
    for (const std::uint32_t i : s.order) {
      const TreeNode& n = s.nodes[i];
      if (i == 0) {
        s.branch_gain[0] = 0.0;
        s.branch_terms[0] = {};
        continue;
      }
      if (!s.evaluated[i] || !s.evaluated[n.parent]) {
        s.evaluated[i] = 0;  // a branch through an unevaluated node is not a candidate
        continue;
      }
      const NodeGain& gain = s.gains[i];
      // δ of eq. 7, guarded: an edge costs at least the distance that could be flown in
      // the time its turn takes (|Δψ|·v_max/ψ̇_max), so a turn in place is not free, and
      // at least min_edge_m.
      const double turn_m = std::fabs(wrapAngle(n.viewpoint.yaw_rad - s.nodes[n.parent].viewpoint.yaw_rad)) *
                            limits.max_velocity_mps / limits.max_yaw_rate_radps;
      const double delta = std::max(n.edge_m, turn_m);
      const double term = search ? gain.visible * edgeFactor(g.lambda_o, delta, g.min_edge_m)
                                 : gain.semantic.total() * edgeFactor(g.lambda_l, delta, g.min_edge_m);
      s.branch_gain[i] = s.branch_gain[n.parent] + term;
      s.branch_terms[i] = s.branch_terms[n.parent];
      s.branch_terms[i] += gain.semantic;
      if (s.branch_gain[i] > best_gain) {
        best_gain = s.branch_gain[i];
        best = i;
      }
    }
    return best;
  }

  const PlanningConfig& config_;
  AdaptiveStrategy& strategy_;
};

}  // namespace

std::unique_ptr<PlannerPolicy> makeSnbvPolicy(const PlanningConfig& config, AdaptiveStrategy& strategy) {
  return std::make_unique<SnbvPolicy>(config, strategy);
}

}  // namespace snbv::planning
