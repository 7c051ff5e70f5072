#pragma once
/// Time-parameterised trajectory through viewpoints (x, y, z, yaw), within the vehicle's
/// limits (paper, Table 1): |v| ≤ v_max, |a| ≤ a_max, |ψ̇| ≤ ψ̇_max.
///
/// Each segment between two viewpoints is a straight line flown from rest to rest: the
/// speed ramps up along half a cosine (the acceleration rises smoothly to a_max and back to
/// 0), cruises, and ramps down the same way (a short segment only ramps up and down), with
/// the acceleration in every setpoint as the autopilot's feed-forward; and a constant yaw rate over
/// the same duration; a segment whose yaw change needs longer than its translation is
/// flown more slowly, so that both finish together. Stopping at every viewpoint is what
/// an NBV planner wants anyway (the view is taken there) and keeps every limit exact.
/// Sampling is allocation-free; building copies the waypoints into fixed storage.

#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <functional>
#include <span>

#include "snbv/common/clock.hpp"
#include "snbv/common/status.hpp"
#include "snbv/msgs/vehicle.hpp"
#include "snbv/planning/config.hpp"

namespace snbv::planning {

/// A viewpoint: position in W [m] and yaw [rad] (heading of B's x axis, CCW from W's x).
struct Viewpoint {
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();
  double yaw_rad = 0.0;
};

/// Wraps an angle into (−π, π].
[[nodiscard]] double wrapAngle(double a_rad) noexcept;

/// Shortest time [s] to fly `length_m` from rest to rest with |v| ≤ v_mps, |a| ≤ a_mps2
/// (the speed profile of Trajectory's segments; 0 for length ≤ 0).
[[nodiscard]] double minTranslationTime_s(double length_m, double v_mps, double a_mps2) noexcept;

/// Answers whether the vehicle (its clearance included) may be at `p_W`: true only for
/// observed free space. The map provides it; it must be callable from the planner thread.
using SafetyCheck = std::function<bool(const Eigen::Vector3d& p_W)>;

/// Joins the viewpoints of `leg` from index `first` on by fewer straight segments: from
/// each kept viewpoint, the farthest later one whose straight segment to it is safe
/// (`is_safe` every `check_step_m`, endpoints included) and passes within `tolerance_m` of
/// every viewpoint in between is the next kept one; the viewpoints in between are dropped
/// (their yaws too: the kept segment turns at a constant rate). The first and last
/// viewpoints always stay, and so does every viewpoint before `first`. Returns the new
/// count (the kept viewpoints are moved to the front, in order). tolerance_m ≤ 0 keeps all.
/// Allocation-free.
[[nodiscard]] std::size_t straighten(std::span<Viewpoint> leg, std::size_t first, double tolerance_m,
                                     const SafetyCheck& is_safe, double check_step_m) noexcept;

class Trajectory {
 public:
  static constexpr std::size_t kMaxViewpoints = 64;

  /// Builds the trajectory through `viewpoints` (the first is the start). Checks each
  /// segment against `is_safe` every `check_step_m` and fails with kUnavailable if any
  /// sample is not safe (the trajectory is then empty). kInvalidArgument for fewer than
  /// one or more than kMaxViewpoints viewpoints, or non-finite values.
  [[nodiscard]] Status build(std::span<const Viewpoint> viewpoints, const LimitsConfig& limits,
                             const SafetyCheck& is_safe, double check_step_m) noexcept;

  /// Total duration [s] (0 for an empty or single-viewpoint trajectory).
  [[nodiscard]] double duration_s() const noexcept { return total_s_; }
  [[nodiscard]] bool empty() const noexcept { return count_ == 0; }
  [[nodiscard]] std::size_t viewpointCount() const noexcept { return count_; }
  [[nodiscard]] const Viewpoint& viewpoint(std::size_t i) const noexcept { return points_[i]; }
  /// Path length [m].
  [[nodiscard]] double length_m() const noexcept;

  /// The setpoint `t_s` seconds after the start (clamped to [0, duration]); `stamp` is
  /// copied into it. Precondition: !empty().
  [[nodiscard]] Setpoint sample(double t_s, TimePoint stamp = {}) const noexcept;

  /// Samples at `rate_hz` from t = 0 into `out`; returns how many were written (stops at
  /// the end of the trajectory or of `out`).
  std::size_t sampleInto(double rate_hz, std::span<Setpoint> out) const noexcept;

 private:
  struct Segment {
    double start_s = 0.0;  ///< time at which the segment begins
    double duration_s = 0.0;
    double length_m = 0.0;
    double v_peak_mps = 0.0;                        ///< cruise speed
    double accel_s = 0.0;                           ///< duration of the acceleration (= deceleration) ramp
    double a_mps2 = 0.0;                            ///< peak acceleration of the ramps
    double yaw_change_rad = 0.0;                    ///< wrapped Δψ, flown at a constant rate
    Eigen::Vector3d dir = Eigen::Vector3d::Zero();  ///< unit direction (zero if length 0)
  };

  /// Distance travelled, speed and acceleration along the segment `t` seconds into `s`.
  static void profile(const Segment& s, double t, double& dist_m, double& speed_mps,
                      double& accel_mps2) noexcept;

  std::array<Viewpoint, kMaxViewpoints> points_{};
  std::array<Segment, kMaxViewpoints> segments_{};
  std::size_t count_ = 0;
  double total_s_ = 0.0;
};

}  // namespace snbv::planning
