#include "snbv/firmware_bridge/pose_history.hpp"

#include <algorithm>
#include <cmath>

namespace snbv {

const char* toString(PoseLookup r) noexcept {
  switch (r) {
    case PoseLookup::kOk: return "ok";
    case PoseLookup::kEmpty: return "no pose yet";
    case PoseLookup::kBeforeHistory: return "before the pose history";
    case PoseLookup::kAfterHistory: return "after the newest pose";
    case PoseLookup::kGap: return "across a gap in the pose stream";
  }
  return "?";
}

PoseHistory::PoseHistory(std::size_t capacity, double max_gap_s) : max_gap_(fromSeconds(max_gap_s)) {
  const std::size_t n = std::max<std::size_t>(2, capacity);
  positions_.t.resize(n);
  positions_.v.resize(n);
  attitudes_.t.resize(n);
  attitudes_.v.resize(n, Eigen::Quaterniond::Identity());
}

template <typename V>
void PoseHistory::Ring<V>::push(TimePoint when, const V& value) noexcept {
  std::size_t slot = 0;
  if (size < t.size()) {
    slot = at(size);
    ++size;
  } else {
    slot = head;  // overwrite the oldest
    head = (head + 1) % t.size();
  }
  t[slot] = when;
  v[slot] = value;
}

template <typename V>
PoseLookup PoseHistory::Ring<V>::bracket(TimePoint when, Duration max_gap, std::size_t& lo,
                                         std::size_t& hi) const noexcept {
  if (size == 0) return PoseLookup::kEmpty;
  if (when < t[at(0)]) return PoseLookup::kBeforeHistory;
  if (when > t[at(size - 1)]) return PoseLookup::kAfterHistory;
  // Binary search for the first sample at or after `when`.
  std::size_t a = 0, b = size - 1;
  while (a < b) {
    const std::size_t m = (a + b) / 2;
    if (t[at(m)] < when) {
      a = m + 1;
    } else {
      b = m;
    }
  }
  hi = a;
  lo = a > 0 && t[at(a)] != when ? a - 1 : a;
  if (t[at(hi)] - t[at(lo)] > max_gap) return PoseLookup::kGap;
  return PoseLookup::kOk;
}

bool PoseHistory::addPosition(TimePoint t, const Eigen::Vector3d& p_W_B) noexcept {
  if (!p_W_B.allFinite()) {
    ++stats_.non_finite;
    return false;
  }
  if (positions_.size > 0 && t <= positions_.t[positions_.at(positions_.size - 1)]) {
    ++stats_.out_of_order;
    return false;
  }
  positions_.push(t, p_W_B);
  ++stats_.positions;
  return true;
}

bool PoseHistory::addAttitude(TimePoint t, const Eigen::Quaterniond& q_W_B) noexcept {
  const double n = q_W_B.norm();
  if (!q_W_B.coeffs().allFinite() || !(n > 0.5 && n < 1.5)) {
    ++stats_.non_finite;
    return false;
  }
  if (attitudes_.size > 0 && t <= attitudes_.t[attitudes_.at(attitudes_.size - 1)]) {
    ++stats_.out_of_order;
    return false;
  }
  attitudes_.push(t, q_W_B.normalized());
  ++stats_.attitudes;
  return true;
}

PoseLookup PoseHistory::lookup(TimePoint t, Eigen::Isometry3d& T_W_B) const noexcept {
  std::size_t p0 = 0, p1 = 0, q0 = 0, q1 = 0;
  const PoseLookup rp = positions_.bracket(t, max_gap_, p0, p1);
  const PoseLookup rq = attitudes_.bracket(t, max_gap_, q0, q1);
  if (rp == PoseLookup::kEmpty || rq == PoseLookup::kEmpty) return PoseLookup::kEmpty;
  if (rp != PoseLookup::kOk) return rp;
  if (rq != PoseLookup::kOk) return rq;
  const auto fraction = [t](TimePoint a, TimePoint b) {
    return b > a ? static_cast<double>((t - a).count()) / static_cast<double>((b - a).count()) : 0.0;
  };
  const std::size_t i0 = positions_.at(p0), i1 = positions_.at(p1);
  const double sp = fraction(positions_.t[i0], positions_.t[i1]);
  const Eigen::Vector3d p = positions_.v[i0] + sp * (positions_.v[i1] - positions_.v[i0]);
  const std::size_t j0 = attitudes_.at(q0), j1 = attitudes_.at(q1);
  const double sq = fraction(attitudes_.t[j0], attitudes_.t[j1]);
  const Eigen::Quaterniond q = attitudes_.v[j0].slerp(sq, attitudes_.v[j1]);  // shortest arc
  T_W_B = Eigen::Isometry3d::Identity();
  T_W_B.linear() = q.normalized().toRotationMatrix();
  T_W_B.translation() = p;
  return PoseLookup::kOk;
}

TimePoint PoseHistory::newest() const noexcept {
  if (positions_.size == 0 || attitudes_.size == 0) return TimePoint{};
  return std::min(positions_.t[positions_.at(positions_.size - 1)],
                  attitudes_.t[attitudes_.at(attitudes_.size - 1)]);
}

void PoseHistory::clear() noexcept {
  positions_.head = positions_.size = 0;
  attitudes_.head = attitudes_.size = 0;
}

}  // namespace snbv
