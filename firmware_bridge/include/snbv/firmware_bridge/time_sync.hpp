#pragma once
/// The autopilot's clock on the companion's: MAVLink TIMESYNC round trips (the companion
/// sends tc1 = 0, ts1 = its own time in ns; ArduPilot answers tc1 = AP_HAL::micros64() *
/// 1000, the time since its boot in ns, with ts1 echoed: GCS_Common.cpp handle_timesync).
///
/// Each answer gives one sample: at companion time t_mid = (ts1 + t_rx) / 2 the autopilot
/// read tc1, so offset = tc1 − t_mid (autopilot − companion), good to ± rtt / 2. Samples
/// with a round trip above `max_rtt_s` are refused (counted). Samples fall into buckets of
/// `bucket_s`; each bucket keeps its sample of the smallest round trip (the most certain,
/// as NTP's clock filter). The estimate is a least-squares line offset(t) = offset_ref +
/// drift · (t − t_ref) through the last `kWindow` buckets (the plain mean until they span
/// `min_drift_span_s`), so a crystal's drift (tens of ppm) does not pile up between answers. An offset that
/// jumps by more than `reset_jump_s` from the line (an autopilot reboot restarts its clock) empties the
/// window (counted) and the estimate starts again.
///
/// Plain data and arithmetic: no allocation, no clock of its own, one thread (the link's).

#include <array>
#include <cstdint>

#include "snbv/common/clock.hpp"

namespace snbv {

struct TimeSyncConfig {
  double max_rtt_s = 0.1;          ///< answers slower than this are refused (too uncertain)
  double bucket_s = 4.0;           ///< one sample (the fastest round trip) kept per this long
  double min_drift_span_s = 60.0;  ///< drift is estimated once the samples span this long
  double reset_jump_s = 0.5;       ///< an offset this far from the line restarts the estimate
  int min_samples = 3;             ///< synced() once this many samples agree
};

struct TimeSyncStats {
  std::uint64_t requests = 0;            ///< TIMESYNC requests sent
  std::uint64_t samples = 0;             ///< answers used
  std::uint64_t rejected_rtt = 0;        ///< answers whose round trip exceeded max_rtt_s (or was negative)
  std::uint64_t rejected_unmatched = 0;  ///< answers to no request of ours (another ts1)
  std::uint64_t resets = 0;              ///< the offset jumped (autopilot reboot): estimate restarted
  double offset_s = 0.0;                 ///< autopilot time − companion time, now
  double drift_ppm = 0.0;                ///< d(offset)/dt [1e-6]: the autopilot's clock runs fast when > 0
  double last_rtt_s = 0.0;
  double min_rtt_s = 0.0;  ///< smallest round trip in the window
};

class TimeSyncEstimator {
 public:
  static constexpr std::size_t kWindow = 32;

  explicit TimeSyncEstimator(const TimeSyncConfig& config = {}) noexcept : config_(config) {}

  /// The ts1 of a request sent at companion time `now` (remembered: only the newest few
  /// requests are matched). Counts a request.
  [[nodiscard]] std::int64_t request(TimePoint now) noexcept;
  /// An answer (tc1 != 0) received at companion time `now`. False when refused (counted).
  bool onAnswer(std::int64_t tc1_ns, std::int64_t ts1_ns, TimePoint now) noexcept;

  /// True once min_samples answers were used since the start (or the last reset).
  [[nodiscard]] bool synced() const noexcept {
    return used_ >= static_cast<std::uint64_t>(config_.min_samples);
  }
  /// Autopilot time − companion time at companion time `t` [ns] (0 before synced()).
  [[nodiscard]] std::int64_t offsetAt(TimePoint t) const noexcept;
  /// Companion time of autopilot time `autopilot_ns` (ns since its boot). Valid when synced().
  [[nodiscard]] TimePoint toCompanion(std::int64_t autopilot_ns) const noexcept;
  /// Companion time of a MAVLink `time_boot_ms` (uint32 ms since boot: it wraps every
  /// 2^32 ms, 49.7 days) heard at companion time `now`. The full time is the one congruent
  /// to it modulo 2^32 ms that lies nearest to the autopilot's time at `now` (from this
  /// estimate, whose TIMESYNC tc1 is 64-bit and does not wrap), so samples on both sides of
  /// a wrap map to consecutive times. Valid when synced().
  [[nodiscard]] TimePoint bootMsToCompanion(std::uint32_t time_boot_ms, TimePoint now) const noexcept;
  /// Stats with offset_s / drift_ppm evaluated at `now`.
  [[nodiscard]] TimeSyncStats stats(TimePoint now) const noexcept;
  TimeSyncStats& counters() noexcept { return stats_; }
  void reset() noexcept;

 private:
  struct Sample {
    double t_s = 0.0;       ///< companion time of the sample, relative to ref_ns_
    double offset_s = 0.0;  ///< relative to ref_offset_ns_
    double rtt_s = 0.0;
  };
  void refit() noexcept;

  TimeSyncConfig config_;
  std::array<std::int64_t, 4> pending_{};  ///< ts1 of the latest requests
  std::size_t pending_next_ = 0;
  std::array<Sample, kWindow> window_{};
  std::size_t head_ = 0;              ///< next slot to write
  std::size_t count_ = 0;             ///< buckets in the window
  std::uint64_t used_ = 0;            ///< answers used since the last reset
  std::int64_t bucket_start_ns_ = 0;  ///< companion time the newest bucket opened
  std::int64_t ref_ns_ = 0;           ///< companion time origin of the window's samples
  std::int64_t ref_offset_ns_ = 0;    ///< offset origin (keeps the doubles small and exact)
  double fit_offset_s_ = 0.0;         ///< line at t = fit_t_s_ (relative to the refs)
  double fit_t_s_ = 0.0;
  double fit_drift_ = 0.0;
  TimeSyncStats stats_{};
};

}  // namespace snbv
