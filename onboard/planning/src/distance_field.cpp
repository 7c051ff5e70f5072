#include "snbv/planning/distance_field.hpp"

#include <algorithm>
#include <limits>

namespace snbv::planning {

DenseDistanceField::DenseDistanceField(const Eigen::Vector3i& min_key, const Eigen::Vector3i& max_key,
                                       Layout layout)
    : layout_(layout), min_key_(min_key), dims_((max_key - min_key).array() + 1) {
  dims_ = dims_.cwiseMax(1);
  if (layout_ == Layout::kBricks) {
    dims_ = (dims_.array() + 3) / 4 * 4;
    bricks_x_ = static_cast<std::size_t>(dims_.x() / 4);
    bricks_y_ = static_cast<std::size_t>(dims_.y() / 4);
  }
  dist2_.assign(static_cast<std::size_t>(dims_.x()) * static_cast<std::size_t>(dims_.y()) *
                    static_cast<std::size_t>(dims_.z()),
                std::numeric_limits<float>::infinity());
  const auto longest = static_cast<std::size_t>(dims_.maxCoeff());
  f_.resize(longest);
  z_.resize(longest + 1);
  v_.resize(longest);
  line_.resize(longest);
  row_seeded_.assign(static_cast<std::size_t>(dims_.y()) * static_cast<std::size_t>(dims_.z()), 0);
  slice_seeded_.assign(static_cast<std::size_t>(dims_.z()), 0);
  fv_.resize(longest);
}

void DenseDistanceField::reset() noexcept {
  std::fill(dist2_.begin(), dist2_.end(), std::numeric_limits<float>::infinity());
  std::fill(row_seeded_.begin(), row_seeded_.end(), std::uint8_t{0});
  std::fill(slice_seeded_.begin(), slice_seeded_.end(), std::uint8_t{0});
}

bool DenseDistanceField::markSeed(const Eigen::Vector3i& key) noexcept {
  if (!contains(key)) return false;
  const Eigen::Vector3i l = key - min_key_;
  markSeedLocal(l.x(), l.y(), l.z());
  return true;
}

void DenseDistanceField::transform() noexcept {
  for (int z = 0; z < dims_.z(); ++z) {
    for (int y = 0; y < dims_.y(); ++y) {
      if (row_seeded_[static_cast<std::size_t>(z) * static_cast<std::size_t>(dims_.y()) +
                      static_cast<std::size_t>(y)] != 0) {
        transformLine(0, 0, y, z);
      }
    }
  }
  for (int z = 0; z < dims_.z(); ++z) {
    if (slice_seeded_[static_cast<std::size_t>(z)] == 0) continue;
    for (int x = 0; x < dims_.x(); ++x) transformLine(1, x, 0, z);
  }
  for (int y = 0; y < dims_.y(); ++y) {
    for (int x = 0; x < dims_.x(); ++x) transformLine(2, x, y, 0);
  }
}

void DenseDistanceField::transformLine(int axis, int x, int y, int z) noexcept {
  const int n = dims_[axis];
  std::size_t* line = line_.data();
  if (layout_ == Layout::kLinear) {
    const std::size_t stride =
        axis == 0   ? 1
        : axis == 1 ? static_cast<std::size_t>(dims_.x())
                    : static_cast<std::size_t>(dims_.x()) * static_cast<std::size_t>(dims_.y());
    const std::size_t start = index(x, y, z);
    for (int q = 0; q < n; ++q) line[q] = start + static_cast<std::size_t>(q) * stride;
  } else {
    // Bricks: coordinate q along the axis is (q >> 2) bricks plus (q & 3) cells.
    const std::size_t inner = axis == 0 ? 1 : axis == 1 ? 4 : 16;
    const std::size_t brick = axis == 0 ? 64 : axis == 1 ? 64 * bricks_x_ : 64 * bricks_x_ * bricks_y_;
    const std::size_t start = index(x, y, z);
    for (int q = 0; q < n; ++q) {
      line[q] = start + static_cast<std::size_t>(q >> 2) * brick + static_cast<std::size_t>(q & 3) * inner;
    }
  }
  bool any = false;
  for (int q = 0; q < n; ++q) {
    const auto i = static_cast<std::size_t>(q);
    f_[i] = dist2_[line[i]];
    any |= f_[i] != std::numeric_limits<float>::infinity();
  }
  if (!any) return;  // no seed reaches this line yet: it stays infinitely far
  if (axis == 0) {
    // First pass: f is 0 at seeds and +∞ elsewhere, so the envelope is the squared
    // distance to the nearest seed on the line: two sweeps, no divisions.
    constexpr float kInf = std::numeric_limits<float>::infinity();
    int last = -1;
    for (int q = 0; q < n; ++q) {
      const auto i = static_cast<std::size_t>(q);
      if (f_[i] == 0.0f) last = q;
      f_[i] = last < 0 ? kInf : static_cast<float>((q - last) * (q - last));
    }
    last = -1;
    for (int q = n - 1; q >= 0; --q) {
      const auto i = static_cast<std::size_t>(q);
      if (f_[i] == 0.0f) last = q;
      if (last >= 0) f_[i] = std::min(f_[i], static_cast<float>((last - q) * (last - q)));
    }
  } else {
    transform1d(n);
  }
  for (int q = 0; q < n; ++q) {
    const auto i = static_cast<std::size_t>(q);
    dist2_[line[i]] = f_[i];
  }
}

void DenseDistanceField::transform1d(int n) noexcept {
  // Lower envelope of the parabolas f(q) + (p − q)² (Felzenszwalb & Huttenlocher), along
  // one line of cells held in f_, in place (the envelope is read from a copy in z_/v_ and
  // the input values kept in f until the output pass). Indices are small non-negative ints.
  constexpr float kInf = std::numeric_limits<float>::infinity();
  float* f = f_.data();
  float* z = z_.data();
  int* v = v_.data();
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
  if (k < 0) return;
  // The output overwrites f, but it reads f[v[j]] for roots v[j] ≤ … in increasing order
  // while q increases; keep the root values first.
  for (int j = 0; j <= k; ++j) fv_[static_cast<std::size_t>(j)] = f[v[j]];
  int j = 0;
  for (int q = 0; q < n; ++q) {
    while (z[j + 1] < static_cast<float>(q)) ++j;
    const float d = static_cast<float>(q - v[j]);
    f[q] = d * d + fv_[static_cast<std::size_t>(j)];
  }
}

}  // namespace snbv::planning
