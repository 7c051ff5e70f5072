#include "snbv/planning/distance_field.hpp"

#include <algorithm>
#include <limits>

namespace snbv::planning {

DenseDistanceField::DenseDistanceField(const Eigen::Vector3i& min_key, const Eigen::Vector3i& max_key)
    : min_key_(min_key), dims_((max_key - min_key).array() + 1) {
  dims_ = dims_.cwiseMax(1);
  dist2_.assign(static_cast<std::size_t>(dims_.x()) * static_cast<std::size_t>(dims_.y()) *
                    static_cast<std::size_t>(dims_.z()),
                std::numeric_limits<float>::infinity());
  const auto longest = static_cast<std::size_t>(dims_.maxCoeff());
  f_.resize(longest);
  z_.resize(longest + 1);
  v_.resize(longest);
}

void DenseDistanceField::reset() noexcept {
  std::fill(dist2_.begin(), dist2_.end(), std::numeric_limits<float>::infinity());
}

bool DenseDistanceField::markSeed(const Eigen::Vector3i& key) noexcept {
  if (!contains(key)) return false;
  const Eigen::Vector3i l = key - min_key_;
  dist2_[index(l.x(), l.y(), l.z())] = 0.0f;
  return true;
}

void DenseDistanceField::transform() noexcept {
  const auto sx = static_cast<std::size_t>(dims_.x());
  const auto sxy = sx * static_cast<std::size_t>(dims_.y());
  for (int z = 0; z < dims_.z(); ++z) {
    for (int y = 0; y < dims_.y(); ++y) transform1d(index(0, y, z), 1, dims_.x());
  }
  for (int z = 0; z < dims_.z(); ++z) {
    for (int x = 0; x < dims_.x(); ++x) transform1d(index(x, 0, z), sx, dims_.y());
  }
  for (int y = 0; y < dims_.y(); ++y) {
    for (int x = 0; x < dims_.x(); ++x) transform1d(index(x, y, 0), sxy, dims_.z());
  }
}

void DenseDistanceField::transform1d(std::size_t start, std::size_t stride, int n) noexcept {
  // Lower envelope of the parabolas f(q) + (p − q)² (Felzenszwalb & Huttenlocher), along
  // one line of cells, in place. Indices are small non-negative ints; u() converts.
  constexpr float kInf = std::numeric_limits<float>::infinity();
  const auto u = [](int i) { return static_cast<std::size_t>(i); };
  float* f = f_.data();
  float* z = z_.data();
  int* v = v_.data();
  for (int q = 0; q < n; ++q) f[q] = dist2_[start + u(q) * stride];
  // Intersection abscissa of the parabolas rooted at q and p.
  const auto meet = [f](int q, int p) {
    return ((f[q] + static_cast<float>(q * q)) - (f[p] + static_cast<float>(p * p))) /
           static_cast<float>(2 * (q - p));
  };
  int k = -1;
  for (int q = 0; q < n; ++q) {
    if (f[q] == kInf) continue;
    while (k >= 0 && meet(q, v[k]) <= z[k]) --k;
    ++k;
    v[k] = q;
    z[k] = k == 0 ? -kInf : meet(q, v[k - 1]);
    z[k + 1] = kInf;
  }
  if (k < 0) return;  // no target on this line: it stays infinitely far
  int j = 0;
  for (int q = 0; q < n; ++q) {
    while (z[j + 1] < static_cast<float>(q)) ++j;
    const float d = static_cast<float>(q - v[j]);
    dist2_[start + u(q) * stride] = d * d + f[v[j]];
  }
}

}  // namespace snbv::planning
