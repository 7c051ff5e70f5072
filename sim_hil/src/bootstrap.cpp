#include "snbv/sim_hil/bootstrap.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <stdexcept>

namespace snbv::sim {

namespace {

double meanOf(const std::vector<double>& v) {
  return std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
}

double resampledMean(const std::vector<double>& v, std::mt19937_64* rng) {
  std::uniform_int_distribution<std::size_t> pick(0, v.size() - 1);
  double s = 0.0;
  for (std::size_t i = 0; i < v.size(); ++i) s += v[pick(*rng)];
  return s / static_cast<double>(v.size());
}

// The q-quantile of sorted values, linearly interpolated between order statistics.
double quantile(const std::vector<double>& sorted, double q) {
  const double at = q * static_cast<double>(sorted.size() - 1);
  const auto i = static_cast<std::size_t>(std::floor(at));
  const std::size_t j = std::min(i + 1, sorted.size() - 1);
  return sorted[i] + (at - static_cast<double>(i)) * (sorted[j] - sorted[i]);
}

}  // namespace

DifferenceInterval bootstrapDifference(const std::vector<double>& a, const std::vector<double>& b,
                                       double level, std::size_t resamples) {
  if (a.empty() || b.empty()) throw std::invalid_argument("bootstrapDifference: a side without values");
  if (!(level > 0.0 && level < 1.0) || resamples == 0)
    throw std::invalid_argument("bootstrapDifference: level or resamples");
  std::mt19937_64 rng(0x5eed'b007u);  // fixed: the same runs give the same report
  std::vector<double> d(resamples);
  for (double& x : d) x = resampledMean(a, &rng) - resampledMean(b, &rng);
  std::sort(d.begin(), d.end());
  const double tail = (1.0 - level) / 2.0;
  return {meanOf(a) - meanOf(b), quantile(d, tail), quantile(d, 1.0 - tail)};
}

}  // namespace snbv::sim
