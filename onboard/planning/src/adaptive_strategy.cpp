#include "snbv/planning/adaptive_strategy.hpp"

namespace snbv::planning {

bool AdaptiveStrategy::beginPlan(std::size_t target_list_size) noexcept {
  begin_event_ = StrategyEvent::kNone;
  grew_ = false;
  if (mode_ == Mode::kDone) return true;
  if (target_list_size > last_size_) {
    // L_tgt grew: K = 0 (acquisition). As in Algorithm 1 (IF grew … ELSIF Count(…)), a
    // plan in which it grew does not test the termination criterion: it neither counts
    // nor breaks the run of plans that met it.
    if (mode_ == Mode::kSearch) begin_event_ = StrategyEvent::kTargetFound;
    mode_ = Mode::kAcquisition;
    grew_ = true;
  }
  last_size_ = target_list_size;
  return searchMode();
}

StrategyEvent AdaptiveStrategy::endPlan(const SemanticTerms& best_branch) noexcept {
  if (mode_ != Mode::kAcquisition || grew_) return StrategyEvent::kNone;
  if (!surroundDominates(best_branch, config_.rho)) {
    consecutive_ = 0;
    return StrategyEvent::kNone;
  }
  if (++consecutive_ < config_.c_thre) return StrategyEvent::kNone;

  // Target k acquired: K = 1, L_tgt cleared, switch to c_tgt-(k+1).
  consecutive_ = 0;
  last_size_ = 0;
  clear_pending_ = true;
  ++target_;
  if (target_ >= target_count_) {
    mode_ = Mode::kDone;
    return StrategyEvent::kMissionDone;
  }
  mode_ = Mode::kSearch;
  return StrategyEvent::kTargetAcquired;
}

}  // namespace snbv::planning
