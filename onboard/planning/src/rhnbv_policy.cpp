// RH-NBV (Bircher et al. 2016), the paper's first baseline: a plain RRT of views with
// their sampled (uniformly random) yaw, branch gain Σ Visible·exp(−λ·path length), the
// first edge flown, exploration done when no branch gains anything.

#include <cmath>

#include "planner_policy.hpp"

namespace snbv::planning {

namespace {

class RhNbvPolicy final : public PlannerPolicy {
 public:
  explicit RhNbvPolicy(const PlanningConfig& config) : config_(config) {}

  RrtConfig treeConfig(const RrtConfig& rrt) const noexcept override {
    RrtConfig plain = rrt;
    plain.rewire = false;  // RH-NBV grows a plain RRT
    return plain;
  }

  Selection select(PlanState& s, bool search) noexcept override {
    (void)search;
    Selection out;
    out.best = bestNode(s);
    if (out.best == kNoParent || s.branch_gain[out.best] <= config_.rhnbv.gain_zero) {
      // Nothing left to see, when every view of a whole tree was scored.
      if (s.tree_complete && s.evaluated_nodes + 1 == s.nodes.size()) out.mode = Mode::kDone;
      out.best = kNoParent;
    }
    return out;
  }

 private:
  /// Gain(n) = Gain(parent) + Visible(n)·exp(−λ·c(n)), c the path length from the root;
  /// the best node of the tree.
  std::uint32_t bestNode(PlanState& s) const noexcept {
    std::uint32_t best = kNoParent;
    double best_gain = 0.0;
    for (const std::uint32_t i : s.order) {
      if (i == 0) {
        s.branch_gain[0] = 0.0;
        continue;
      }
      const TreeNode& n = s.nodes[i];
      if (!s.evaluated[i] || !s.evaluated[n.parent]) {
        s.evaluated[i] = 0;
        continue;
      }
      s.branch_gain[i] =
          s.branch_gain[n.parent] + s.gains[i].visible * std::exp(-config_.rhnbv.lambda * n.cost_m);
      s.branch_terms[i] = {};
      if (s.branch_gain[i] > best_gain) {
        best_gain = s.branch_gain[i];
        best = i;
      }
    }
    return best;
  }

  const PlanningConfig& config_;
};

}  // namespace

std::unique_ptr<PlannerPolicy> makeRhNbvPolicy(const PlanningConfig& config) {
  return std::make_unique<RhNbvPolicy>(config);
}

}  // namespace snbv::planning
