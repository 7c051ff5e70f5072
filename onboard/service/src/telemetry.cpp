#include "snbv/service/telemetry.hpp"

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <iterator>
#include <type_traits>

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
  char line[LogRecord::kTextChars];
  std::size_t next_row = 0;
  while (formatCounters(c, &next_row, line, sizeof line) > 0)
    log_.log(LogLevel::kInfo, "counters", "%s", line);
  const auto& in = c.cycles[static_cast<std::size_t>(ServiceThread::kIngest)];
  const auto& pl = c.cycles[static_cast<std::size_t>(ServiceThread::kPlanning)];
  const auto& co = c.cycles[static_cast<std::size_t>(ServiceThread::kControl)];
  log_.log(LogLevel::kInfo, "telemetry",
           "p50/p99/max ms: ingest %.1f/%.1f/%.1f, planning %.0f/%.0f/%.0f, control %.2f/%.2f/%.2f; "
           "overruns %llu/%llu/%llu",
           in.p50_s * 1e3, in.p99_s * 1e3, in.max_s * 1e3, pl.p50_s * 1e3, pl.p99_s * 1e3, pl.max_s * 1e3,
           co.p50_s * 1e3, co.p99_s * 1e3, co.max_s * 1e3, static_cast<unsigned long long>(in.overruns),
           static_cast<unsigned long long>(pl.overruns), static_cast<unsigned long long>(co.overruns));
}

StatusCounters statusCounters(const ServiceCounterValues& c) noexcept {
  StatusCounters s;
#define SNBV_COUNTER_TO_STATUS_(type, name, status, meaning) s.status += c.name;
  SNBV_SERVICE_COUNTERS(SNBV_COUNTER_TO_STATUS_)
#undef SNBV_COUNTER_TO_STATUS_
  return s;
}

namespace {

int formatValue(char* out, std::size_t size, const char* name, std::uint64_t v) noexcept {
  return std::snprintf(out, size, "%s %llu", name, static_cast<unsigned long long>(v));
}
int formatValue(char* out, std::size_t size, const char* name, double v) noexcept {
  return std::snprintf(out, size, "%s %.4g", name, v);
}
int formatValue(char* out, std::size_t size, const char* name, LinkState v) noexcept {
  return std::snprintf(out, size, "%s %s", name, toString(v));
}
template <typename T>
int formatValue(char* out, std::size_t size, const char* name, T v) noexcept
    requires(std::is_integral_v<T> && !std::is_same_v<T, std::uint64_t>) {
  return formatValue(out, size, name, static_cast<std::uint64_t>(v));
}

/// Row `i`'s "name value" into `out`; the characters it needs.
int formatRow(const ServiceCounterValues& c, std::size_t i, char* out, std::size_t size) noexcept {
  std::size_t row = 0;
#define SNBV_COUNTER_FORMAT_(type, name, status, meaning) \
  if (row++ == i) return formatValue(out, size, #name, c.name);
  SNBV_SERVICE_COUNTERS(SNBV_COUNTER_FORMAT_)
#undef SNBV_COUNTER_FORMAT_
  return 0;
}

}  // namespace

std::size_t formatCounters(const ServiceCounterValues& c, std::size_t* next, char* out,
                           std::size_t size) noexcept {
  constexpr std::size_t kRows = std::size(kServiceCounterRows);
  if (size == 0) return 0;
  out[0] = '\0';
  std::size_t used = 0;
  char pair[96];
  while (*next < kRows) {
    const int n = formatRow(c, *next, pair, sizeof pair);
    if (n <= 0) break;
    const std::size_t len = std::min(static_cast<std::size_t>(n), sizeof pair - 1);
    const std::size_t sep = used == 0 ? 0 : 2;
    if (used + sep + len + 1 > size) {
      if (used > 0) break;  // the next record takes it
      // A pair longer than a whole record: cut, so that the lines still advance.
    }
    const std::size_t room = size - 1 - used;
    const std::size_t take = std::min(sep + len, room);
    std::memcpy(out + used, ", ", std::min<std::size_t>(sep, take));
    if (take > sep) std::memcpy(out + used + sep, pair, take - sep);
    used += take;
    out[used] = '\0';
    ++*next;
  }
  return used;
}

void LoggingTelemetry::mesh(const mapping::Mesh& mesh) noexcept {
  log_.log(LogLevel::kDebug, "telemetry", "mesh: %zu triangles", mesh.vertices_W.size() / 3);
}

}  // namespace snbv
