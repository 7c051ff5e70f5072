#include "snbv/perception/instance_table.hpp"

#include <algorithm>
#include <cassert>
#include <limits>

#include "snbv/msgs/frames.hpp"

namespace snbv {

InstanceTable::InstanceTable(int capacity)
    : capacity_(capacity),
      votes_(static_cast<std::size_t>(capacity) * kClassCount, 0u),
      total_(static_cast<std::size_t>(capacity), 0u),
      class_(static_cast<std::size_t>(capacity), kBackgroundClass) {
  assert(capacity >= 1 && capacity < kNotSeenByRgb);
}

InstanceId InstanceTable::create(ClassId cls) noexcept {
  if (cls >= kClassCount) {
    ++stats_.bad_votes;
    return kNoInstance;
  }
  if (size_ >= capacity_) {
    ++stats_.exhausted;
    return kNoInstance;
  }
  ++size_;
  const auto id = static_cast<InstanceId>(size_);
  const auto row = static_cast<std::size_t>(size_ - 1);
  class_[row] = cls;
  votes_[row * kClassCount + cls] = 1;
  total_[row] = 1;
  ++stats_.created;
  ++stats_.votes;
  return id;
}

Status InstanceTable::vote(InstanceId id, ClassId cls) noexcept {
  if (!contains(id)) {
    ++stats_.bad_votes;
    return {StatusCode::kNotFound, "no such instance"};
  }
  if (cls >= kClassCount) {
    ++stats_.bad_votes;
    return {StatusCode::kInvalidArgument, "unknown class"};
  }
  const auto row = static_cast<std::size_t>(id - 1);
  std::uint32_t* v = &votes_[row * kClassCount];
  constexpr auto kMax = std::numeric_limits<std::uint32_t>::max();
  if (v[cls] < kMax) ++v[cls];
  if (total_[row] < kMax) ++total_[row];
  ++stats_.votes;
  // Plurality with ties kept: a class flips only when another strictly outvotes it.
  if (cls != class_[row] && v[cls] > v[class_[row]]) {
    class_[row] = cls;
    ++stats_.class_flips;
  }
  return Status::ok();
}

ClassId InstanceTable::classOf(InstanceId id) const noexcept {
  return contains(id) ? class_[static_cast<std::size_t>(id - 1)] : kBackgroundClass;
}

std::uint32_t InstanceTable::votes(InstanceId id, ClassId cls) const noexcept {
  if (!contains(id) || cls >= kClassCount) return 0;
  return votes_[static_cast<std::size_t>(id - 1) * kClassCount + cls];
}

std::uint32_t InstanceTable::totalVotes(InstanceId id) const noexcept {
  return contains(id) ? total_[static_cast<std::size_t>(id - 1)] : 0u;
}

void InstanceTable::clear() noexcept {
  std::fill(votes_.begin(), votes_.end(), 0u);
  std::fill(total_.begin(), total_.end(), 0u);
  std::fill(class_.begin(), class_.end(), kBackgroundClass);
  size_ = 0;
}

}  // namespace snbv
