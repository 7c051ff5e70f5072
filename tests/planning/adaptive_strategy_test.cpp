#include "snbv/planning/adaptive_strategy.hpp"

#include <gtest/gtest.h>

using namespace snbv::planning;

namespace {

snbv::TerminationConfig config(double rho, int c_thre) {
  snbv::TerminationConfig c;
  c.rho = rho;
  c.c_thre = c_thre;
  return c;
}

const SemanticTerms kTargetStillRich{5.0, 5.0, 20.0};    // 20 < 10·(5+5)
const SemanticTerms kSurroundDominates{0.1, 0.1, 50.0};  // 50 > 10·0.2

}  // namespace

TEST(AdaptiveStrategy, SearchUntilTargetListGrows) {
  AdaptiveStrategy s(config(10.0, 3), 1);
  EXPECT_TRUE(s.beginPlan(0));
  EXPECT_EQ(s.endPlan({}), StrategyEvent::kNone);
  EXPECT_EQ(s.mode(), Mode::kSearch);
  EXPECT_FALSE(s.beginPlan(4));  // L_tgt grew: K = 0
  EXPECT_EQ(s.lastBeginEvent(), StrategyEvent::kTargetFound);
  EXPECT_EQ(s.mode(), Mode::kAcquisition);
  EXPECT_FALSE(s.beginPlan(4));  // no growth: stays in acquisition
  EXPECT_EQ(s.lastBeginEvent(), StrategyEvent::kNone);
}

TEST(AdaptiveStrategy, TerminationNeedsCThreConsecutivePlans) {
  AdaptiveStrategy s(config(10.0, 3), 1);
  (void)s.beginPlan(10);  // found: this plan is not tested
  EXPECT_EQ(s.endPlan(kSurroundDominates), StrategyEvent::kNone);
  EXPECT_EQ(s.consecutiveTerminationPlans(), 0);
  (void)s.beginPlan(10);
  EXPECT_EQ(s.endPlan(kSurroundDominates), StrategyEvent::kNone);
  EXPECT_EQ(s.consecutiveTerminationPlans(), 1);
  (void)s.beginPlan(10);
  EXPECT_EQ(s.endPlan(kSurroundDominates), StrategyEvent::kNone);
  (void)s.beginPlan(10);
  EXPECT_EQ(s.endPlan(kTargetStillRich), StrategyEvent::kNone);  // streak broken
  EXPECT_EQ(s.consecutiveTerminationPlans(), 0);
  for (int i = 0; i < 2; ++i) {
    (void)s.beginPlan(10);
    EXPECT_EQ(s.endPlan(kSurroundDominates), StrategyEvent::kNone);
  }
  (void)s.beginPlan(10);
  EXPECT_EQ(s.endPlan(kSurroundDominates), StrategyEvent::kMissionDone);
  EXPECT_EQ(s.mode(), Mode::kDone);
  EXPECT_TRUE(s.shouldClearTargetList());
  EXPECT_FALSE(s.shouldClearTargetList());  // once
}

TEST(AdaptiveStrategy, PlansInWhichTheTargetListGrewAreNotTested) {
  // Algorithm 1: IF L_tgt grew THEN K = 0 ELSIF Count(S_surround ≫ …): a growing plan
  // neither counts towards c_thre nor breaks the run.
  AdaptiveStrategy s(config(10.0, 2), 1);
  (void)s.beginPlan(5);  // found
  EXPECT_EQ(s.endPlan(kSurroundDominates), StrategyEvent::kNone);
  EXPECT_EQ(s.consecutiveTerminationPlans(), 0);
  (void)s.beginPlan(5);
  EXPECT_EQ(s.endPlan(kSurroundDominates), StrategyEvent::kNone);
  EXPECT_EQ(s.consecutiveTerminationPlans(), 1);
  (void)s.beginPlan(9);  // more target voxels seen: not tested, even with a rich branch
  EXPECT_EQ(s.endPlan(kTargetStillRich), StrategyEvent::kNone);
  EXPECT_EQ(s.consecutiveTerminationPlans(), 1);
  (void)s.beginPlan(9);
  EXPECT_EQ(s.endPlan(kSurroundDominates), StrategyEvent::kMissionDone);
}

TEST(AdaptiveStrategy, FullMissionOverTwoTargets) {
  // search → acquisition → termination → next target → search → acquisition → done.
  AdaptiveStrategy s(config(10.0, 1), 2);
  EXPECT_TRUE(s.beginPlan(0));
  EXPECT_EQ(s.targetIndex(), 0u);
  EXPECT_FALSE(s.beginPlan(3));
  EXPECT_EQ(s.endPlan(kSurroundDominates), StrategyEvent::kNone);  // the plan that found it
  EXPECT_FALSE(s.beginPlan(3));
  EXPECT_EQ(s.endPlan(kSurroundDominates), StrategyEvent::kTargetAcquired);
  EXPECT_TRUE(s.searchMode());
  EXPECT_EQ(s.targetIndex(), 1u);
  EXPECT_TRUE(s.shouldClearTargetList());
  // The caller cleared L_tgt; the next target's list starts from zero.
  EXPECT_TRUE(s.beginPlan(0));
  EXPECT_EQ(s.endPlan(kSurroundDominates), StrategyEvent::kNone);  // no termination in search
  EXPECT_FALSE(s.beginPlan(2));
  EXPECT_EQ(s.lastBeginEvent(), StrategyEvent::kTargetFound);
  EXPECT_EQ(s.endPlan(kSurroundDominates), StrategyEvent::kNone);
  EXPECT_FALSE(s.beginPlan(2));
  EXPECT_EQ(s.endPlan(kTargetStillRich), StrategyEvent::kNone);
  EXPECT_FALSE(s.beginPlan(2));
  EXPECT_EQ(s.endPlan(kSurroundDominates), StrategyEvent::kMissionDone);
  EXPECT_EQ(s.mode(), Mode::kDone);
  EXPECT_TRUE(s.beginPlan(100));  // done is final: growth no longer matters
  EXPECT_EQ(s.mode(), Mode::kDone);
}

TEST(AdaptiveStrategy, CriterionIsStrictAndScaledByRho) {
  EXPECT_FALSE(AdaptiveStrategy::surroundDominates({1.0, 1.0, 20.0}, 10.0));  // equal: not ≫
  EXPECT_TRUE(AdaptiveStrategy::surroundDominates({1.0, 1.0, 20.1}, 10.0));
  EXPECT_FALSE(AdaptiveStrategy::surroundDominates({0.0, 0.0, 0.0}, 10.0));  // nothing to see
}
