#pragma once
/// The vehicle's recent poses from the autopilot's stream, to pose camera frames at their
/// stamps: positions (LOCAL_POSITION_NED) and attitudes (ATTITUDE_QUATERNION) in two
/// fixed rings, each sample stamped in the companion's clock (TimeSyncEstimator).
///
/// lookup(t) interpolates between the two samples around t: position linearly, attitude by
/// slerp. It refuses (and the caller counts) a t before the oldest or after the newest
/// sample, and a t whose two samples are more than `max_gap_s` apart (a dropped stream): a
/// frame is never fused with a guessed pose. The error of linear interpolation over a
/// sample spacing h is at most a_max · h² / 8 (position) and yaw_acc_max · h² / 8 (yaw);
/// PoseHistoryTest states the bounds it checks.
///
/// Memory: both rings sized at construction; add*() and lookup() never allocate. Not
/// thread-safe: the owner serialises (the service holds it under a mutex).

#include <Eigen/Geometry>
#include <cstdint>
#include <vector>

#include "snbv/common/clock.hpp"

namespace snbv {

enum class PoseLookup : std::uint8_t {
  kOk,
  kEmpty,          ///< no position or no attitude yet
  kBeforeHistory,  ///< older than the oldest sample kept
  kAfterHistory,   ///< newer than the newest sample (the stream has not caught up, or stopped)
  kGap,            ///< the samples around t are more than max_gap_s apart
};
[[nodiscard]] const char* toString(PoseLookup r) noexcept;

struct PoseHistoryStats {
  std::uint64_t positions = 0;
  std::uint64_t attitudes = 0;
  std::uint64_t out_of_order = 0;  ///< samples not newer than the newest one kept (dropped)
  std::uint64_t non_finite = 0;    ///< NaN/Inf or zero quaternions (dropped)
};

class PoseHistory {
 public:
  /// `capacity` samples per ring (e.g. 2 s at 50 Hz = 100); `max_gap_s` as above.
  PoseHistory(std::size_t capacity, double max_gap_s);

  /// A position of B in W at companion time `t`. False (counted) when out of order or NaN.
  bool addPosition(TimePoint t, const Eigen::Vector3d& p_W_B) noexcept;
  /// An attitude q_W_B at `t`. False (counted) when out of order, NaN or not normalisable.
  bool addAttitude(TimePoint t, const Eigen::Quaterniond& q_W_B) noexcept;

  /// T_W_B at `t`, interpolated. kOk fills `T_W_B`; anything else leaves it unchanged.
  [[nodiscard]] PoseLookup lookup(TimePoint t, Eigen::Isometry3d& T_W_B) const noexcept;
  /// Newest time covered by both rings (TimePoint{} when empty).
  [[nodiscard]] TimePoint newest() const noexcept;
  [[nodiscard]] const PoseHistoryStats& stats() const noexcept { return stats_; }
  void clear() noexcept;

 private:
  template <typename V>
  struct Ring {
    std::vector<TimePoint> t;
    std::vector<V> v;
    std::size_t head = 0;  ///< index of the oldest sample
    std::size_t size = 0;
    [[nodiscard]] std::size_t at(std::size_t i) const noexcept { return (head + i) % t.size(); }
    void push(TimePoint when, const V& value) noexcept;
    /// Indices (logical) of the samples around `when`; false when outside.
    [[nodiscard]] PoseLookup bracket(TimePoint when, Duration max_gap, std::size_t& lo,
                                     std::size_t& hi) const noexcept;
  };
  Ring<Eigen::Vector3d> positions_;
  Ring<Eigen::Quaterniond> attitudes_;
  Duration max_gap_;
  PoseHistoryStats stats_{};
};

}  // namespace snbv
