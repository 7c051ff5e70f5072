#include "snbv/planning/trajectory.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace snbv::planning {

double wrapAngle(double a_rad) noexcept {
  double a = std::fmod(a_rad + std::numbers::pi, 2.0 * std::numbers::pi);
  if (a <= 0.0) a += 2.0 * std::numbers::pi;
  return a - std::numbers::pi;
}

namespace {

/// A ramp from rest to speed v with peak acceleration a lasts kRamp·v/a: the speed follows
/// half a cosine, v/2·(1 − cos(π t/t_a)), so the acceleration a·sin(π t/t_a) rises from 0
/// and falls back to 0 (no step for the autopilot's thrust vector to follow). It covers
/// v·t_a/2, as a linear ramp of the same duration does.
constexpr double kRamp = std::numbers::pi / 2.0;

}  // namespace

double minTranslationTime_s(double length, double v, double a) noexcept {
  if (length <= 0.0) return 0.0;
  if (length >= kRamp * v * v / a) return length / v + kRamp * v / a;  // reaches v, cruises
  return 2.0 * std::sqrt(kRamp * length / a);                          // ramps up, then down
}

namespace {

/// Distance from `p` to the segment a–b.
double distanceToSegment(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                         const Eigen::Vector3d& b) noexcept {
  const Eigen::Vector3d ab = b - a;
  const double len2 = ab.squaredNorm();
  const double f = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (a + f * ab - p).norm();
}

bool segmentSafe(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const SafetyCheck& is_safe,
                 double step) noexcept {
  const Eigen::Vector3d d = b - a;
  const auto samples = static_cast<int>(std::ceil(d.norm() / step));
  for (int k = 0; k <= samples; ++k) {
    const double f = samples > 0 ? static_cast<double>(k) / samples : 0.0;
    if (!is_safe(a + f * d)) return false;
  }
  return true;
}

}  // namespace

std::size_t straighten(std::span<Viewpoint> leg, std::size_t first, double tolerance_m,
                       const SafetyCheck& is_safe, double check_step_m) noexcept {
  const std::size_t n = leg.size();
  if (tolerance_m <= 0.0 || first + 2 >= n) return n;
  const double step = check_step_m > 0.0 ? check_step_m : 0.05;
  std::size_t kept = first + 1;  // leg[0..first] stay where they are
  std::size_t i = first;         // the last kept viewpoint, in the original indexing
  while (i + 1 < n) {
    std::size_t j = n - 1;
    for (; j > i + 1; --j) {
      bool near = true;
      for (std::size_t k = i + 1; k < j && near; ++k) {
        near = distanceToSegment(leg[k].p_W, leg[i].p_W, leg[j].p_W) <= tolerance_m;
      }
      if (near && segmentSafe(leg[i].p_W, leg[j].p_W, is_safe, step)) break;
    }
    leg[kept++] = leg[j];  // kept ≤ j: never overwrites one still to be read
    i = j;
  }
  return kept;
}

Status Trajectory::build(std::span<const Viewpoint> viewpoints, const LimitsConfig& limits,
                         const SafetyCheck& is_safe, double check_step_m) noexcept {
  count_ = 0;
  total_s_ = 0.0;
  if (viewpoints.empty() || viewpoints.size() > kMaxViewpoints) {
    return {StatusCode::kInvalidArgument, "trajectory needs 1 to kMaxViewpoints viewpoints"};
  }
  for (const Viewpoint& vp : viewpoints) {
    if (!vp.p_W.allFinite() || !std::isfinite(vp.yaw_rad)) {
      return {StatusCode::kInvalidArgument, "non-finite viewpoint"};
    }
  }
  const double v_max = limits.max_velocity_mps;
  const double a_max = limits.max_acceleration_mps2;
  const double yaw_rate_max = limits.max_yaw_rate_radps;
  const double step = check_step_m > 0.0 ? check_step_m : 0.05;

  double t = 0.0;
  for (std::size_t i = 0; i + 1 < viewpoints.size(); ++i) {
    const Viewpoint& a = viewpoints[i];
    const Viewpoint& b = viewpoints[i + 1];
    Segment& s = segments_[i];
    s = Segment{};
    s.start_s = t;
    const Eigen::Vector3d d = b.p_W - a.p_W;
    s.length_m = d.norm();
    s.dir = s.length_m > 0.0 ? Eigen::Vector3d(d / s.length_m) : Eigen::Vector3d::Zero();
    s.yaw_change_rad = wrapAngle(b.yaw_rad - a.yaw_rad);

    const double t_translate = minTranslationTime_s(s.length_m, v_max, a_max);
    const double t_yaw = std::fabs(s.yaw_change_rad) / yaw_rate_max;
    s.duration_s = std::max(t_translate, t_yaw);
    if (s.length_m > 0.0) {
      // Ramp up, cruise, ramp down in duration T over length L with peak acceleration a:
      // L = v·(T − t_a), t_a = kRamp·v/a, so the cruise speed v solves (kRamp/a)·v² − T·v + L = 0;
      // the smaller root keeps v ≤ v_max since T ≥ T_min. Near-equal T and T_min can make
      // the discriminant slightly negative by rounding.
      const double T = s.duration_s;
      const double disc = std::max(0.0, T * T - 4.0 * kRamp * s.length_m / a_max);
      s.v_peak_mps = std::min(v_max, (T - std::sqrt(disc)) * a_max / (2.0 * kRamp));
      s.a_mps2 = a_max;
      s.accel_s = kRamp * s.v_peak_mps / a_max;
      // Rounding of v_peak may leave the profile a hair short of L; stretching the
      // cruise keeps the segment's length exact (duration changes by rounding only).
      s.duration_s = s.length_m / s.v_peak_mps + s.accel_s;
      s.duration_s = std::max(s.duration_s, t_yaw);
    }
    // Collision check along the straight segment, endpoints included.
    if (!segmentSafe(a.p_W, b.p_W, is_safe, step)) {
      count_ = 0;
      total_s_ = 0.0;
      return {StatusCode::kUnavailable, "trajectory passes through space not observed free"};
    }
    t += s.duration_s;
  }
  if (viewpoints.size() == 1 && !is_safe(viewpoints[0].p_W)) {
    return {StatusCode::kUnavailable, "viewpoint is not in observed free space"};
  }
  std::copy(viewpoints.begin(), viewpoints.end(), points_.begin());
  count_ = viewpoints.size();
  total_s_ = t;
  return Status::ok();
}

double Trajectory::length_m() const noexcept {
  double l = 0.0;
  for (std::size_t i = 0; i + 1 < count_; ++i) l += segments_[i].length_m;
  return l;
}

void Trajectory::profile(const Segment& s, double t, double& dist_m, double& speed_mps,
                         double& accel_mps2) noexcept {
  dist_m = 0.0;
  speed_mps = 0.0;
  accel_mps2 = 0.0;
  if (s.length_m <= 0.0 || t <= 0.0) return;
  // Cruise time from the (possibly yaw-stretched) duration; the profile is symmetric.
  const double ta = s.accel_s;
  const double cruise_s = s.duration_s - 2.0 * ta;
  const double v = s.v_peak_mps;
  // The ramp u seconds from rest: distance, speed and acceleration of the half cosine.
  const auto ramp = [&](double u, double& d, double& w, double& acc) {
    const double phase = std::numbers::pi * u / ta;
    d = 0.5 * v * (u - ta / std::numbers::pi * std::sin(phase));
    w = 0.5 * v * (1.0 - std::cos(phase));
    acc = s.a_mps2 * std::sin(phase);
  };
  if (t < ta) {
    ramp(t, dist_m, speed_mps, accel_mps2);
  } else if (t < ta + cruise_s) {
    dist_m = 0.5 * v * ta + v * (t - ta);
    speed_mps = v;
  } else if (t < s.duration_s) {
    double d = 0.0;
    ramp(s.duration_s - t, d, speed_mps, accel_mps2);
    dist_m = s.length_m - d;
    accel_mps2 = -accel_mps2;
  } else {
    dist_m = s.length_m;
  }
  dist_m = std::clamp(dist_m, 0.0, s.length_m);
}

Setpoint Trajectory::sample(double t_s, TimePoint stamp) const noexcept {
  Setpoint sp;
  sp.stamp = stamp;
  const double t = std::clamp(t_s, 0.0, total_s_);
  // Find the segment (few segments: linear scan).
  std::size_t i = 0;
  while (i + 2 < count_ && t >= segments_[i].start_s + segments_[i].duration_s) ++i;
  if (count_ < 2) {
    sp.p_W = points_[0].p_W;
    sp.yaw_rad = wrapAngle(points_[0].yaw_rad);
    return sp;
  }
  const Segment& s = segments_[i];
  const double local = std::clamp(t - s.start_s, 0.0, s.duration_s);
  double dist = 0.0;
  double speed = 0.0;
  double accel = 0.0;
  profile(s, local, dist, speed, accel);
  sp.p_W = points_[i].p_W + dist * s.dir;
  sp.v_W = speed * s.dir;
  sp.a_W = accel * s.dir;
  const double yaw_rate = s.duration_s > 0.0 ? s.yaw_change_rad / s.duration_s : 0.0;
  const bool moving = local < s.duration_s;
  sp.yaw_rad = wrapAngle(points_[i].yaw_rad + yaw_rate * local);
  sp.yaw_rate_radps = moving ? yaw_rate : 0.0;
  return sp;
}

std::size_t Trajectory::sampleInto(double rate_hz, std::span<Setpoint> out) const noexcept {
  if (count_ == 0 || rate_hz <= 0.0) return 0;
  const double dt = 1.0 / rate_hz;
  std::size_t n = 0;
  for (; n < out.size(); ++n) {
    const double t = static_cast<double>(n) * dt;
    if (t > total_s_ + 1e-12) break;
    out[n] = sample(t);
  }
  return n;
}

}  // namespace snbv::planning
