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

/// Every counter the service keeps (README "Counters" says what each one means).
struct ServiceCounters {
  std::array<CycleSnapshot, kServiceThreadCount> cycles{};   ///< per thread, by ServiceThread
  std::array<bool, kServiceThreadCount> alive{};             ///< pinged within stall_timeout_s
  std::array<bool, kServiceThreadCount> priority_granted{};  ///< affinity/priority/nice as configured
  // Frames (ingest + mapping thread).
  std::uint64_t frames_in = 0;             ///< accepted into the frame queue
  std::uint64_t frames_dropped_full = 0;   ///< rule 1: queue full at arrival
  std::uint64_t frames_dropped_stale = 0;  ///< rule 2: older than max_frame_age_s at its turn
  std::uint64_t frames_rejected =
      0;  ///< bad frames: too large, null data (queue), or refused by labeler/integrator
  std::uint64_t frames_integrated = 0;
  std::uint64_t frames_dropped_no_pose =
      0;  ///< no autopilot pose at the stamp (frame_pose.source autopilot): the next two
  std::uint64_t frames_pose_outside =
      0;  ///< stamp before the pose history, or after its newest sample past wait_s
  std::uint64_t frames_pose_gap = 0;  ///< the pose samples around the stamp are over max_gap_s apart
  std::size_t frame_queue_high_water = 0;
  std::size_t frame_queue_capacity = 0;
  double map_lock_wait_max_s = 0.0;  ///< longest the mapping thread waited for the map
  // Map pool.
  std::size_t map_blocks_in_use = 0;
  std::size_t map_blocks_capacity = 0;
  std::size_t map_blocks_high_water = 0;
  std::uint64_t map_blocks_evicted = 0;
  std::uint64_t map_blocks_refused = 0;
  // Planning.
  std::uint64_t plans = 0;
  std::uint64_t plans_published = 0;  ///< trajectories handed to the control thread
  std::uint64_t plans_hold = 0;       ///< found nothing worth flying to
  std::uint64_t plans_overrun = 0;    ///< past the budget: discarded, previous trajectory kept
  double plan_snapshot_max_s = 0.0;   ///< longest map snapshot (the planner's time under the map lock)
  // Control and link.
  std::uint64_t setpoints_sent = 0;          ///< trajectory setpoints given to the link
  std::uint64_t hold_setpoints = 0;          ///< holds given to the link (no trajectory, stopping)
  std::uint64_t setpoints_refused = 0;       ///< refused by the link (down, holding after recovery)
  std::uint64_t control_missed_periods = 0;  ///< control periods skipped (woke later than one period)
  LinkState link_state = LinkState::kDown;
  std::uint64_t link_losses = 0;
  std::uint64_t link_recoveries = 0;
  std::uint64_t link_state_updates = 0;   ///< vehicle states received
  std::uint64_t link_control_losses = 0;  ///< the autopilot left GUIDED or disarmed while we flew
  std::uint64_t autopilot_reboots = 0;    ///< seen by its uptime / time_boot_ms going back
  double clock_offset_s = 0.0;            ///< autopilot clock − ours (TIMESYNC estimate, now)
  double clock_drift_ppm = 0.0;           ///< its drift against ours
  std::uint64_t timesync_samples = 0;     ///< TIMESYNC answers used
  std::uint64_t timesync_rejected = 0;    ///< answers refused (slow round trip, not ours)
  std::uint64_t timesync_resets = 0;      ///< the offset jumped (autopilot reboot): estimate restarted
  std::uint64_t stream_requests = 0;      ///< SET_MESSAGE_INTERVAL sent (first tries and retries)
  std::uint64_t streams_stopped = 0;      ///< acked streams that went silent (requested again)
  std::uint64_t failure_holds = 0;        ///< holds sent first on an onboard fault (a stuck thread)
  std::uint64_t stale_plans = 0;          ///< trajectories made before the last hold, never flown
  std::uint64_t bus_tx_dropped = 0;       ///< frames the link's transport dropped (CAN: ring full, retry
                                          ///< timeout, errors; serial: ring full; UDP: no peer, socket full)
  std::size_t bus_tx_high_water = 0;      ///< deepest the transport's TX / RX queues have been [CAN frames;
                                          ///< serial/UDP bytes]
  std::size_t bus_rx_high_water = 0;
  std::uint64_t bus_reconnects = 0;  ///< emulated bus: times the port re-joined a restarted hub (serial:
                                     ///< the device reopened; UDP: the peer learnt again)
  // Telemetry and health.
  std::uint64_t meshes = 0;
  std::uint64_t meshes_skipped = 0;  ///< mesh copy steps put off: the map was busy (retried next cycle)
  std::uint64_t meshes_failed = 0;   ///< meshes dropped: their vectors could not grow (out of memory)
  std::uint64_t mesh_blocks_truncated = 0;  ///< block copies left out of the mesh: mesh_max_blocks reached
  double mesh_lock_hold_max_s = 0.0;        ///< longest map lock hold of one mesh copy step
  std::uint64_t watchdog_sent = 0;
  std::uint64_t watchdog_withheld = 0;  ///< due but a thread was stuck
  std::uint64_t log_dropped = 0;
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
