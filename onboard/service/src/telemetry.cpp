#include "snbv/service/telemetry.hpp"

#include <cstdio>

namespace snbv {

const char* toString(ServiceThread t) noexcept {
  switch (t) {
    case ServiceThread::kIngest: return "ingest";
    case ServiceThread::kPlanning: return "planning";
    case ServiceThread::kControl: return "control";
    case ServiceThread::kTelemetry: return "telemetry";
  }
  return "?";
}

const char* toString(planning::Mode m) noexcept {
  switch (m) {
    case planning::Mode::kSearch: return "search";
    case planning::Mode::kAcquisition: return "acquisition";
    case planning::Mode::kDone: return "done";
  }
  return "?";
}

std::size_t formatStatus(const MissionStatus& s, char* out, std::size_t size) noexcept {
  if (size == 0) return 0;
  const std::string_view target = className(s.target_class);
  const int n =
      std::snprintf(out, size, "mode %s, target %.*s (%zu/%zu), link %s%s%s", toString(s.mode),
                    static_cast<int>(target.size()), target.data(),
                    s.target_count == 0 ? 0 : std::min(s.target_index + 1, s.target_count), s.target_count,
                    toString(s.link), s.holding ? ", holding" : "", s.stopping ? ", stopping" : "");
  return n < 0 ? 0 : std::min(static_cast<std::size_t>(n), size - 1);
}

void LoggingTelemetry::path(const planning::Trajectory& trajectory, TimePoint) noexcept {
  if (trajectory.empty()) return;
  const planning::Viewpoint& goal = trajectory.viewpoint(trajectory.viewpointCount() - 1);
  log_.log(LogLevel::kDebug, "telemetry",
           "path: %zu viewpoints, %.1f m, %.1f s to (%.2f, %.2f, %.2f) yaw %.2f", trajectory.viewpointCount(),
           trajectory.length_m(), trajectory.duration_s(), goal.p_W.x(), goal.p_W.y(), goal.p_W.z(),
           goal.yaw_rad);
}

void LoggingTelemetry::status(const MissionStatus& s) noexcept {
  if (has_last_ && s.mode == last_.mode && s.target_index == last_.target_index && s.link == last_.link &&
      s.stopping == last_.stopping && s.ready == last_.ready && s.holding == last_.holding) {
    return;
  }
  char text[160];
  formatStatus(s, text, sizeof text);
  log_.log(LogLevel::kInfo, "telemetry", "%s", text);
  last_ = s;
  has_last_ = true;
}

void LoggingTelemetry::counters(const ServiceCounters& c) noexcept {
  const TimePoint now = clock_.now();
  if (!first_ && now < next_) return;
  first_ = false;
  next_ = now + period_;
  const auto& in = c.cycles[static_cast<std::size_t>(ServiceThread::kIngest)];
  const auto& pl = c.cycles[static_cast<std::size_t>(ServiceThread::kPlanning)];
  const auto& co = c.cycles[static_cast<std::size_t>(ServiceThread::kControl)];
  log_.log(LogLevel::kInfo, "telemetry",
           "frames %llu in, %llu integrated, %llu full, %llu stale, %llu bad, %llu no pose (%llu gap); map "
           "%zu/%zu "
           "blocks; plans %llu (%llu flown, %llu hold, %llu overrun); autopilot clock %+.4f s, %.1f ppm",
           static_cast<unsigned long long>(c.frames_in), static_cast<unsigned long long>(c.frames_integrated),
           static_cast<unsigned long long>(c.frames_dropped_full),
           static_cast<unsigned long long>(c.frames_dropped_stale),
           static_cast<unsigned long long>(c.frames_rejected),
           static_cast<unsigned long long>(c.frames_dropped_no_pose),
           static_cast<unsigned long long>(c.frames_pose_gap), c.map_blocks_in_use, c.map_blocks_capacity,
           static_cast<unsigned long long>(c.plans), static_cast<unsigned long long>(c.plans_published),
           static_cast<unsigned long long>(c.plans_hold), static_cast<unsigned long long>(c.plans_overrun),
           c.clock_offset_s, c.clock_drift_ppm);
  log_.log(LogLevel::kInfo, "telemetry",
           "p50/p99/max ms: ingest %.1f/%.1f/%.1f, planning %.0f/%.0f/%.0f, control %.2f/%.2f/%.2f; "
           "overruns %llu/%llu/%llu; link %s, watchdog %llu sent %llu withheld",
           in.p50_s * 1e3, in.p99_s * 1e3, in.max_s * 1e3, pl.p50_s * 1e3, pl.p99_s * 1e3, pl.max_s * 1e3,
           co.p50_s * 1e3, co.p99_s * 1e3, co.max_s * 1e3, static_cast<unsigned long long>(in.overruns),
           static_cast<unsigned long long>(pl.overruns), static_cast<unsigned long long>(co.overruns),
           toString(c.link_state), static_cast<unsigned long long>(c.watchdog_sent),
           static_cast<unsigned long long>(c.watchdog_withheld));
}

void LoggingTelemetry::mesh(const mapping::Mesh& mesh) noexcept {
  log_.log(LogLevel::kDebug, "telemetry", "mesh: %zu triangles", mesh.vertices_W.size() / 3);
}

}  // namespace snbv
