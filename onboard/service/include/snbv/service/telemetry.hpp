#pragma once
/// What the service tells the outside world, and the interface it tells it through.
///
/// The telemetry thread calls a `TelemetrySink` once per telemetry period with the vehicle
/// pose, the counters and the mission status, whenever the planner published a new path,
/// and every mesh_period_s with the map mesh. The DDS publisher (onboard/dds) implements
/// it; `LoggingTelemetry` writes status changes and a counter line to the log, and
/// `NullTelemetry` does nothing. Calls come from the telemetry thread only; a sink must not
/// block (it delays the watchdog feeding) and should not allocate per call except for the
/// mesh, which is built on that thread anyway.

#include <array>
#include <cstddef>
#include <cstdint>

#include "snbv/common/clock.hpp"
#include "snbv/common/logger.hpp"
#include "snbv/firmware_bridge/autopilot_link.hpp"
#include "snbv/firmware_bridge/dronecan_node.hpp"
#include "snbv/mapping/mesh.hpp"
#include "snbv/msgs/vehicle.hpp"
#include "snbv/planning/adaptive_strategy.hpp"
#include "snbv/planning/trajectory.hpp"
#include "snbv/service/counters.hpp"
#include "snbv/service/cycle_stats.hpp"

namespace snbv {

/// The service's threads, in the order of the topology table.
enum class ServiceThread : std::uint8_t { kIngest = 0, kPlanning = 1, kControl = 2, kTelemetry = 3 };
inline constexpr std::size_t kServiceThreadCount = 4;
[[nodiscard]] const char* toString(ServiceThread t) noexcept;
[[nodiscard]] const char* toString(planning::Mode m) noexcept;

/// Mode and target, as STATUS= and the status topic show them.
struct MissionStatus {
  planning::Mode mode = planning::Mode::kSearch;
  std::size_t target_index = 0;  ///< k, 0-based (== target_count when all are acquired)
  std::size_t target_count = 0;
  ClassId target_class = kBackgroundClass;  ///< class of target k (the last one when done)
  bool holding = true;    ///< no trajectory being flown (start-up, planner found nothing, stop)
  bool stopping = false;  ///< SIGTERM/SIGINT received: holding, planning stopped
  LinkState link = LinkState::kDown;
  bool ready = false;  ///< READY=1 sent (the service is up; the link may still be down)
};

/// Every counter the service keeps: the per-thread parts, and the rows of the counter
/// table (counters.hpp, README "Counters").
struct ServiceCounters : ServiceCounterValues {
  std::array<CycleSnapshot, kServiceThreadCount> cycles{};   ///< per thread, by ServiceThread
  std::array<bool, kServiceThreadCount> alive{};             ///< pinged within stall_timeout_s
  std::array<bool, kServiceThreadCount> priority_granted{};  ///< affinity/priority/nice as configured
};

class TelemetrySink {
 public:
  virtual ~TelemetrySink() = default;
  virtual void pose(const VehicleState& state) noexcept = 0;
  /// A new trajectory, flown from `since`.
  virtual void path(const planning::Trajectory& trajectory, TimePoint since) noexcept = 0;
  virtual void status(const MissionStatus& status) noexcept = 0;
  virtual void counters(const ServiceCounters& counters) noexcept = 0;
  virtual void mesh(const mapping::Mesh& mesh) noexcept = 0;
};

class NullTelemetry final : public TelemetrySink {
 public:
  void pose(const VehicleState&) noexcept override {}
  void path(const planning::Trajectory&, TimePoint) noexcept override {}
  void status(const MissionStatus&) noexcept override {}
  void counters(const ServiceCounters&) noexcept override {}
  void mesh(const mapping::Mesh&) noexcept override {}
};

/// Logs status changes, each new path, and every `counter_period` one line of counters.
class LoggingTelemetry final : public TelemetrySink {
 public:
  LoggingTelemetry(Logger& log, const Clock& clock,
                   Duration counter_period = std::chrono::seconds(10)) noexcept
      : log_(log), clock_(clock), period_(counter_period) {}
  void pose(const VehicleState&) noexcept override {}
  void path(const planning::Trajectory& trajectory, TimePoint since) noexcept override;
  void status(const MissionStatus& status) noexcept override;
  void counters(const ServiceCounters& counters) noexcept override;
  void mesh(const mapping::Mesh& mesh) noexcept override;

 private:
  Logger& log_;
  const Clock& clock_;
  Duration period_;
  TimePoint next_{};
  bool first_ = true;
  MissionStatus last_{};
  bool has_last_ = false;
};

/// "mode search, target person (1/1), link up" — the STATUS= line. Returns its length.
std::size_t formatStatus(const MissionStatus& status, char* out, std::size_t size) noexcept;

}  // namespace snbv
