#pragma once
/// The global instance table (Grinvald et al. 2019): one entry per object instance seen
/// so far, identified by a stable id 1..capacity (the ids of LabelImage::instance), with
/// one class vote per frame in which a detector mask was associated with it. The class of
/// an instance is the class with the most votes; a tie keeps the current class, so a
/// class flips only when another class strictly outvotes it.
///
/// Memory: capacity × kClassCount × 4 bytes, allocated in the constructor (332 KB for
/// 1024 instances). No allocation afterwards. One thread at a time.

#include <cstdint>
#include <vector>

#include "snbv/common/status.hpp"
#include "snbv/msgs/coco.hpp"

namespace snbv {

using InstanceId = std::uint16_t;

struct InstanceTableStats {
  std::uint64_t created = 0;
  std::uint64_t votes = 0;
  std::uint64_t class_flips = 0;  ///< votes that changed an instance's class
  std::uint64_t exhausted = 0;    ///< create() refused because the table was full
  std::uint64_t bad_votes = 0;    ///< vote() for an unknown id or class
};

class InstanceTable {
 public:
  /// Precondition: 1 ≤ capacity ≤ 65534 (ids 0 and 0xFFFF are the LabelImage markers).
  explicit InstanceTable(int capacity);

  /// A new instance whose first vote is `cls`. Returns its id, or kNoInstance when the
  /// table is full or `cls` is not a known class (counted). O(1).
  [[nodiscard]] InstanceId create(ClassId cls) noexcept;
  /// One vote for `cls`. kNotFound for an id not in the table, kInvalidArgument for an
  /// unknown class (both counted). O(1).
  [[nodiscard]] Status vote(InstanceId id, ClassId cls) noexcept;

  [[nodiscard]] bool contains(InstanceId id) const noexcept { return id >= 1 && id <= size_; }
  /// Majority class; kBackgroundClass for an id not in the table.
  [[nodiscard]] ClassId classOf(InstanceId id) const noexcept;
  [[nodiscard]] std::uint32_t votes(InstanceId id, ClassId cls) const noexcept;
  [[nodiscard]] std::uint32_t totalVotes(InstanceId id) const noexcept;

  [[nodiscard]] int size() const noexcept { return size_; }
  [[nodiscard]] int capacity() const noexcept { return capacity_; }
  [[nodiscard]] const InstanceTableStats& stats() const noexcept { return stats_; }
  [[nodiscard]] std::size_t bufferBytes() const noexcept {
    return votes_.size() * sizeof(std::uint32_t) + total_.size() * sizeof(std::uint32_t) + class_.size();
  }
  /// Forgets every instance (ids restart at 1); counters stay.
  void clear() noexcept;

 private:
  int capacity_;
  int size_ = 0;
  std::vector<std::uint32_t> votes_;  // capacity × kClassCount
  std::vector<std::uint32_t> total_;  // capacity
  std::vector<ClassId> class_;        // capacity
  InstanceTableStats stats_;
};

}  // namespace snbv
