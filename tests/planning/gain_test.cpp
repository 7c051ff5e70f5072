#include "snbv/planning/gain.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

using namespace snbv::planning;

namespace {
constexpr snbv::ClassId kPerson = 1;
constexpr snbv::ClassId kChair = 57;
constexpr double kInf = std::numeric_limits<double>::infinity();
}  // namespace

TEST(SemanticCase, EveryCaseOfEquation5) {
  EXPECT_EQ(semanticCase(true, false, snbv::kBackgroundClass, kPerson), SemanticCase::kUnknown);
  EXPECT_EQ(semanticCase(false, true, kPerson, kPerson), SemanticCase::kRefine);
  EXPECT_EQ(semanticCase(false, true, kChair, kPerson), SemanticCase::kSurround);
  EXPECT_EQ(semanticCase(false, true, snbv::kBackgroundClass, kPerson), SemanticCase::kNone);
  EXPECT_EQ(semanticCase(false, false, kChair, kPerson), SemanticCase::kNone);  // FREE
}

TEST(RefineFactor, KnownAnswers) {
  // N_rays = N_exp and w = 0: both factors are 1.
  EXPECT_DOUBLE_EQ(refineFactor(8.0, 8.0, 0.0), 1.0);
  // |N_rays − N_exp| = 1: 1 − 1/2 = 0.5; w = 1: 1 − 1/2 = 0.5.
  EXPECT_DOUBLE_EQ(refineFactor(7.0, 8.0, 1.0), 0.25);
  // |Δ| = 3: 1 − 3/4 = 0.25; w = 3: 1 − 3/4 = 0.25.
  EXPECT_DOUBLE_EQ(refineFactor(11.0, 8.0, 3.0), 0.0625);
  // Symmetric in N_rays around N_exp; decreasing in w.
  EXPECT_DOUBLE_EQ(refineFactor(5.0, 8.0, 2.0), refineFactor(11.0, 8.0, 2.0));
  EXPECT_GT(refineFactor(8.0, 8.0, 1.0), refineFactor(8.0, 8.0, 10.0));
}

TEST(AddSemanticGain, KnownAnswersPerCase) {
  snbv::GainConfig g;
  g.lambda_1 = 0.5;
  g.lambda_2 = 2.0;
  g.eta_tgt = 5.0;
  g.n_exp = 8.0;
  SemanticTerms t;
  addSemanticGain(SemanticCase::kUnknown, 2.0, 0.0, 0.0, g, t);
  EXPECT_DOUBLE_EQ(t.unknown, std::exp(-1.0));
  addSemanticGain(SemanticCase::kRefine, 0.0, 7.0, 1.0, g, t);
  EXPECT_DOUBLE_EQ(t.refine, 5.0 * 0.25);
  addSemanticGain(SemanticCase::kSurround, 0.5, 0.0, 0.0, g, t);
  EXPECT_DOUBLE_EQ(t.surround, std::exp(-1.0));
  addSemanticGain(SemanticCase::kNone, 0.0, 8.0, 0.0, g, t);
  EXPECT_DOUBLE_EQ(t.total(), 2.0 * std::exp(-1.0) + 1.25);
}

TEST(AddSemanticGain, QuadraticDiscount) {
  snbv::GainConfig g;
  g.lambda_1 = 1.0;
  g.c_1 = snbv::DiscountCost::kQuadratic;
  SemanticTerms t;
  addSemanticGain(SemanticCase::kUnknown, 2.0, 0.0, 0.0, g, t);
  EXPECT_DOUBLE_EQ(t.unknown, std::exp(-4.0));
}

TEST(AddSemanticGain, EmptyTargetListGivesNoDistanceTerms) {
  snbv::GainConfig g;
  SemanticTerms t;
  addSemanticGain(SemanticCase::kUnknown, kInf, 0.0, 0.0, g, t);
  addSemanticGain(SemanticCase::kSurround, kInf, 0.0, 0.0, g, t);
  EXPECT_EQ(t.total(), 0.0);
}

TEST(EdgeFactor, ReciprocalWithGuard) {
  EXPECT_DOUBLE_EQ(edgeFactor(2.0, 0.5, 0.1), 1.0);
  EXPECT_DOUBLE_EQ(edgeFactor(1.0, 0.0, 0.1), 10.0);  // δ → 0 is clamped
  EXPECT_DOUBLE_EQ(edgeFactor(1.0, 0.05, 0.1), 10.0);
  EXPECT_TRUE(std::isfinite(edgeFactor(1.0, 0.0, 0.001)));
}

TEST(BranchGain, Equation7InBothModes) {
  snbv::GainConfig g;
  g.lambda_o = 1.0;
  g.lambda_l = 2.0;
  g.min_edge_m = 0.1;
  std::vector<NodeGain> branch(2);
  branch[0].visible = 100.0;
  branch[0].semantic = {1.0, 2.0, 3.0};
  branch[0].edge_m = 1.0;
  branch[1].visible = 50.0;
  branch[1].semantic = {0.5, 0.0, 1.5};
  branch[1].edge_m = 2.0;
  // K = 1: Σ Visible / (λ_o δ) = 100/1 + 50/2.
  EXPECT_DOUBLE_EQ(branchGain(branch, true, g), 125.0);
  // K = 0: Σ Semantic / (λ_l δ) = 6/2 + 2/4.
  EXPECT_DOUBLE_EQ(branchGain(branch, false, g), 3.5);
  const SemanticTerms s = branchTerms(branch);
  EXPECT_DOUBLE_EQ(s.unknown, 1.5);
  EXPECT_DOUBLE_EQ(s.refine, 2.0);
  EXPECT_DOUBLE_EQ(s.surround, 4.5);
}
