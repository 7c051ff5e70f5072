#pragma once
/// The paper's gains (§3.3), as plain functions of one voxel or one branch. No map here:
/// the gain evaluator classifies each visible voxel with the map's one state function and
/// feeds the result in. All functions are pure, noexcept and allocation-free.

#include <cmath>
#include <cstddef>
#include <limits>
#include <span>

#include "snbv/msgs/coco.hpp"
#include "snbv/planning/config.hpp"

namespace snbv::planning {

/// c(d) of eq. 5.
[[nodiscard]] inline double discountCost(DiscountCost c, double d_m) noexcept {
  return c == DiscountCost::kQuadratic ? d_m * d_m : d_m;
}

/// exp(−λ·c(d)). With L_tgt empty the distance is +∞ and the term is 0.
[[nodiscard]] inline double discount(DiscountCost c, double lambda, double d_m) noexcept {
  if (!(d_m < std::numeric_limits<double>::infinity())) return 0.0;
  return std::exp(-lambda * discountCost(c, d_m));
}

/// f(m_l) of eq. 6: (1 − |N_rays − N_exp| / (1 + |N_rays − N_exp|)) · (1 − w / (1 + w)).
/// Largest (1) for a voxel hit by exactly N_exp rays and never observed (w = 0); it
/// favours views that see a target voxel at the expected ray density and that refine
/// voxels with little weight.
[[nodiscard]] inline double refineFactor(double n_rays, double n_exp, double weight) noexcept {
  const double dev = std::fabs(n_rays - n_exp);
  const double w = weight > 0.0 ? weight : 0.0;
  return (1.0 - dev / (1.0 + dev)) * (1.0 - w / (1.0 + w));
}

/// The case of eq. 5 a visible voxel falls in.
enum class SemanticCase {
  kUnknown,   ///< con1: s = UNKNOWN → exp(−λ1·c1(d))
  kRefine,    ///< con2: s = OCCUPIED and c = c_tgt-k → η_tgt·f(m)
  kSurround,  ///< con3: s = OCCUPIED, c ≠ c_tgt-k, c ≠ background → exp(−λ2·c2(d))
  kNone,      ///< otherwise (FREE, or OCCUPIED background) → 0
};

[[nodiscard]] inline SemanticCase semanticCase(bool unknown, bool occupied, ClassId voxel_class,
                                               ClassId target_class) noexcept {
  if (unknown) return SemanticCase::kUnknown;
  if (!occupied) return SemanticCase::kNone;
  if (voxel_class == target_class) return SemanticCase::kRefine;
  if (voxel_class != kBackgroundClass) return SemanticCase::kSurround;
  return SemanticCase::kNone;
}

/// Semantic gain split into the three sums the termination criterion compares.
struct SemanticTerms {
  double unknown = 0.0;   ///< S_unknown
  double refine = 0.0;    ///< S_refine
  double surround = 0.0;  ///< S_surround
  [[nodiscard]] double total() const noexcept { return unknown + refine + surround; }
  SemanticTerms& operator+=(const SemanticTerms& o) noexcept {
    unknown += o.unknown;
    refine += o.refine;
    surround += o.surround;
    return *this;
  }
};

/// Adds S_gain(M_l, m_l) of one visible voxel (eq. 5) to `terms`.
/// `d_m`: shortest distance from the voxel to L_tgt (+∞ when L_tgt is empty);
/// `n_rays`: rays from the viewpoint that hit the voxel; `weight`: its TSDF weight.
inline void addSemanticGain(SemanticCase kind, double d_m, double n_rays, double weight, const GainConfig& g,
                            SemanticTerms& terms) noexcept {
  switch (kind) {
    case SemanticCase::kUnknown: terms.unknown += discount(g.c_1, g.lambda_1, d_m); break;
    case SemanticCase::kRefine: terms.refine += g.eta_tgt * refineFactor(n_rays, g.n_exp, weight); break;
    case SemanticCase::kSurround: terms.surround += discount(g.c_2, g.lambda_2, d_m); break;
    case SemanticCase::kNone: break;
  }
}

/// f(δ) = 1/(λ·δ) of eq. 7, with δ clamped to at least `min_edge_m` so that a node that
/// barely moves (δ → 0) cannot win on an unbounded factor.
[[nodiscard]] inline double edgeFactor(double lambda, double delta_m, double min_edge_m) noexcept {
  const double d = delta_m > min_edge_m ? delta_m : min_edge_m;
  return 1.0 / (lambda * d);
}

/// Gains of one node b_j of a branch, with the edge δ from its parent b_{j−1}.
struct NodeGain {
  double visible = 0.0;    ///< Visible(M_o, b_j): UNKNOWN voxels seen in the depth frustum
  SemanticTerms semantic;  ///< Semantic(M_l, b_j), split
  double edge_m = 0.0;     ///< δ_{b_{j−1}}^{b_j}
};

/// Eq. 7 over the nodes b_1..b_n of a branch: K·Σ Visible·f_o(δ) + (1−K)·Σ Semantic·f_l(δ).
[[nodiscard]] inline double branchGain(std::span<const NodeGain> nodes, bool search_mode,
                                       const GainConfig& g) noexcept {
  double sum = 0.0;
  for (const NodeGain& n : nodes) {
    sum += search_mode ? n.visible * edgeFactor(g.lambda_o, n.edge_m, g.min_edge_m)
                       : n.semantic.total() * edgeFactor(g.lambda_l, n.edge_m, g.min_edge_m);
  }
  return sum;
}

/// The S terms of a branch (sums over its nodes, unweighted), which Algorithm 1 compares.
[[nodiscard]] inline SemanticTerms branchTerms(std::span<const NodeGain> nodes) noexcept {
  SemanticTerms t;
  for (const NodeGain& n : nodes) t += n.semantic;
  return t;
}

}  // namespace snbv::planning
