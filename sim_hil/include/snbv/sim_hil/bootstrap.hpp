#pragma once
/// \file
/// Confidence of a difference between two planners' figures over a handful of seeds: the
/// percentile bootstrap interval of the difference of means (Efron & Tibshirani, "An
/// Introduction to the Bootstrap", 1993, ch. 13). Each side is resampled with replacement on
/// its own (the two sides may have lost different seeds to runs that never got a value), so
/// the interval is no narrower than a paired one would be. The resampling generator has a
/// fixed seed: the same figures give the same interval, and a report made twice from the same
/// runs is the same report.

#include <cstddef>
#include <vector>

namespace snbv::sim {

struct DifferenceInterval {
  double difference = 0.0;  ///< mean(a) − mean(b)
  double low = 0.0;         ///< lower percentile bound of the difference
  double high = 0.0;        ///< upper percentile bound
  /// Both bounds on one side of 0: the sign of the difference is not an accident of the seeds.
  bool excludesZero() const { return low > 0.0 || high < 0.0; }
};

/// The `level` (e.g. 0.9) percentile interval of mean(a) − mean(b) from `resamples` bootstrap
/// resamples. Requires a and b non-empty, 0 < level < 1 and resamples ≥ 1.
DifferenceInterval bootstrapDifference(const std::vector<double>& a, const std::vector<double>& b,
                                       double level = 0.9, std::size_t resamples = 10000);

}  // namespace snbv::sim
