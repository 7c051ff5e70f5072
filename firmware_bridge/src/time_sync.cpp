#include "snbv/firmware_bridge/time_sync.hpp"

#include <algorithm>
#include <cmath>

namespace snbv {

std::int64_t TimeSyncEstimator::request(TimePoint now) noexcept {
  // ts1 = 0 would read as "no timestamp"; the companion's clock is never at 0 anyway.
  const std::int64_t ts1 = std::max<std::int64_t>(1, now.time_since_epoch().count());
  pending_[pending_next_] = ts1;
  pending_next_ = (pending_next_ + 1) % pending_.size();
  ++stats_.requests;
  return ts1;
}

void TimeSyncEstimator::reset() noexcept {
  count_ = 0;
  head_ = 0;
  used_ = 0;
  fit_drift_ = 0.0;
}

bool TimeSyncEstimator::onAnswer(std::int64_t tc1_ns, std::int64_t ts1_ns, TimePoint now) noexcept {
  if (std::find(pending_.begin(), pending_.end(), ts1_ns) == pending_.end() || ts1_ns == 0) {
    ++stats_.rejected_unmatched;
    return false;
  }
  const std::int64_t now_ns = now.time_since_epoch().count();
  const std::int64_t rtt_ns = now_ns - ts1_ns;
  if (rtt_ns < 0 || static_cast<double>(rtt_ns) * 1e-9 > config_.max_rtt_s) {
    ++stats_.rejected_rtt;
    return false;
  }
  for (auto& p : pending_) {
    if (p == ts1_ns) p = 0;  // each request is answered once
  }
  const std::int64_t mid_ns = ts1_ns + rtt_ns / 2;
  const std::int64_t offset_ns = tc1_ns - mid_ns;
  if (count_ > 0) {
    const double predicted = static_cast<double>(offsetAt(TimePoint{Duration{mid_ns}}));
    if (std::fabs(static_cast<double>(offset_ns) - predicted) * 1e-9 > config_.reset_jump_s) {
      ++stats_.resets;
      reset();
    }
  }
  if (count_ == 0) {
    ref_ns_ = mid_ns;
    ref_offset_ns_ = offset_ns;
  }
  const Sample sample{static_cast<double>(mid_ns - ref_ns_) * 1e-9,
                      static_cast<double>(offset_ns - ref_offset_ns_) * 1e-9,
                      static_cast<double>(rtt_ns) * 1e-9};
  const auto bucket = static_cast<std::int64_t>(config_.bucket_s * 1e9);
  if (count_ > 0 && mid_ns - bucket_start_ns_ < bucket) {
    Sample& newest = window_[(head_ + kWindow - 1) % kWindow];
    if (sample.rtt_s <= newest.rtt_s) newest = sample;  // the bucket keeps its fastest round trip
  } else {
    window_[head_] = sample;
    head_ = (head_ + 1) % kWindow;
    count_ = std::min(count_ + 1, kWindow);
    bucket_start_ns_ = mid_ns;
  }
  ++used_;
  ++stats_.samples;
  stats_.last_rtt_s = static_cast<double>(rtt_ns) * 1e-9;
  refit();
  return true;
}

void TimeSyncEstimator::refit() noexcept {
  double st = 0.0, so = 0.0, t_min = 1e300, t_max = -1e300, rtt_min = 1e300;
  for (std::size_t i = 0; i < count_; ++i) {
    st += window_[i].t_s;
    so += window_[i].offset_s;
    t_min = std::min(t_min, window_[i].t_s);
    t_max = std::max(t_max, window_[i].t_s);
    rtt_min = std::min(rtt_min, window_[i].rtt_s);
  }
  const double n = static_cast<double>(count_);
  fit_t_s_ = st / n;
  fit_offset_s_ = so / n;
  fit_drift_ = 0.0;
  if (count_ >= 3 && t_max - t_min >= config_.min_drift_span_s) {
    double stt = 0.0, sto = 0.0;
    for (std::size_t i = 0; i < count_; ++i) {
      const double dt = window_[i].t_s - fit_t_s_;
      stt += dt * dt;
      sto += dt * (window_[i].offset_s - fit_offset_s_);
    }
    if (stt > 0.0) fit_drift_ = sto / stt;
  }
  stats_.min_rtt_s = rtt_min;
}

std::int64_t TimeSyncEstimator::offsetAt(TimePoint t) const noexcept {
  if (count_ == 0) return 0;
  const double t_s = static_cast<double>(t.time_since_epoch().count() - ref_ns_) * 1e-9;
  const double off_s = fit_offset_s_ + fit_drift_ * (t_s - fit_t_s_);
  return ref_offset_ns_ + static_cast<std::int64_t>(std::llround(off_s * 1e9));
}

TimePoint TimeSyncEstimator::toCompanion(std::int64_t autopilot_ns) const noexcept {
  // t_c + offset(t_c) = t_a with offset linear in t_c: one division, no iteration.
  const double a_rel = static_cast<double>(autopilot_ns - ref_ns_ - ref_offset_ns_) * 1e-9;
  const double t_rel = (a_rel - fit_offset_s_ + fit_drift_ * fit_t_s_) / (1.0 + fit_drift_);
  return TimePoint{Duration{ref_ns_ + static_cast<std::int64_t>(std::llround(t_rel * 1e9))}};
}

TimePoint TimeSyncEstimator::bootMsToCompanion(std::uint32_t time_boot_ms, TimePoint now) const noexcept {
  constexpr std::int64_t kWrapMs = std::int64_t{1} << 32;
  const std::int64_t autopilot_now_ms = (now.time_since_epoch().count() + offsetAt(now)) / 1000000;
  // The number of wraps k that puts k · 2^32 + time_boot_ms nearest to the autopilot's now.
  const std::int64_t d = autopilot_now_ms - static_cast<std::int64_t>(time_boot_ms) + kWrapMs / 2;
  std::int64_t wraps = d >= 0 ? d / kWrapMs : -((-d + kWrapMs - 1) / kWrapMs);
  if (wraps < 0) wraps = 0;  // no time before its boot
  return toCompanion((wraps * kWrapMs + static_cast<std::int64_t>(time_boot_ms)) * 1000000);
}

TimeSyncStats TimeSyncEstimator::stats(TimePoint now) const noexcept {
  TimeSyncStats s = stats_;
  s.offset_s = static_cast<double>(offsetAt(now)) * 1e-9;
  s.drift_ppm = fit_drift_ * 1e6;
  return s;
}

}  // namespace snbv
