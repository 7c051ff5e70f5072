#pragma once
/// Algorithm 1 of the paper: the adaptive switch between search (K = 1) and acquisition
/// (K = 0) with the termination criterion, over a queue of targets A_1..A_N.
///
/// Per planning iteration the planner calls, in order:
///   1. beginPlan(|L_tgt|) after maintaining L_tgt: returns K for this plan. L_tgt grew
///      since the last plan → K = 0 (acquisition).
///   2. (evaluates gains with that K and picks the best branch)
///   3. endPlan(S terms of the best branch): checks S_surround > ρ·(S_unknown + S_refine);
///      when that held for c_thre consecutive plans, target k is done: K = 1, the caller
///      must clear L_tgt (shouldClearTargetList()), and the next target is pursued; after
///      the last target the mission is done and the vehicle holds.
/// One owner thread (the planner). Allocation-free.

#include <cstddef>
#include <cstdint>

#include "snbv/planning/config.hpp"
#include "snbv/planning/gain.hpp"

namespace snbv::planning {

enum class Mode : std::uint8_t {
  kSearch,       ///< K = 1: visibility gain, looking for target k
  kAcquisition,  ///< K = 0: semantic gain around the instance in L_tgt
  kDone,         ///< every target acquired: hold
};

enum class StrategyEvent : std::uint8_t {
  kNone,
  kTargetFound,     ///< L_tgt of target k grew from empty: acquisition starts
  kTargetAcquired,  ///< termination criterion met for target k
  kMissionDone,     ///< the last target was acquired
};

class AdaptiveStrategy {
 public:
  /// `target_count` ≥ 1 targets, pursued in order.
  AdaptiveStrategy(const TerminationConfig& config, std::size_t target_count) noexcept
      : config_(config), target_count_(target_count) {}

  /// Step 1: K for this plan, given |L_tgt| after maintenance.
  [[nodiscard]] bool beginPlan(std::size_t target_list_size) noexcept;
  /// Step 3: the S terms of the chosen branch. Returns the event it caused.
  StrategyEvent endPlan(const SemanticTerms& best_branch) noexcept;

  /// True once after a target was acquired: the caller clears L_tgt before the next plan.
  [[nodiscard]] bool shouldClearTargetList() noexcept {
    const bool c = clear_pending_;
    clear_pending_ = false;
    return c;
  }

  [[nodiscard]] bool searchMode() const noexcept { return mode_ != Mode::kAcquisition; }  ///< K
  [[nodiscard]] Mode mode() const noexcept { return mode_; }
  [[nodiscard]] std::size_t targetIndex() const noexcept { return target_; }  ///< k (0-based)
  [[nodiscard]] int consecutiveTerminationPlans() const noexcept { return consecutive_; }
  [[nodiscard]] StrategyEvent lastBeginEvent() const noexcept { return begin_event_; }

  /// The criterion itself: S_surround ≫ S_unknown + S_refine, "≫" being ρ×.
  [[nodiscard]] static bool surroundDominates(const SemanticTerms& s, double rho) noexcept {
    return s.surround > rho * (s.unknown + s.refine);
  }

 private:
  TerminationConfig config_;
  std::size_t target_count_;
  std::size_t target_ = 0;
  Mode mode_ = Mode::kSearch;
  std::size_t last_size_ = 0;
  int consecutive_ = 0;
  bool grew_ = false;  ///< L_tgt grew in this plan: the criterion is not tested
  bool clear_pending_ = false;
  StrategyEvent begin_event_ = StrategyEvent::kNone;
};

}  // namespace snbv::planning
