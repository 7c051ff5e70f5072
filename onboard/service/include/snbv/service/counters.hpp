#pragma once
/// The service's counters, declared once: one row per counter in SNBV_SERVICE_COUNTERS.
/// From the table come the ServiceCounters snapshot's members, the atomic cells the
/// threads count into (ServiceCounterCells), the snapshot copy, the counter lines of the
/// log (LoggingTelemetry), the counters of the status message (StatusCounters: the DDS
/// status topic) and README.md's "Counters" table (a test compares them).
///
///   C(type, name, status, meaning)
///     type     std::uint64_t: events since start; std::size_t: a level or high-water mark;
///              double: seconds (`_s`) or ppm; LinkState.
///     status   the status message field the value is added into (StatusCounters), or
///              `none`.
///     meaning  what it counts, for the README and the reader.
///
/// Adding a counter is one row here; the thread that knows the value stores it into its
/// cell (`cells.<name>`).

#include <atomic>
#include <cstddef>
#include <cstdint>

#include "snbv/firmware_bridge/autopilot_link.hpp"

// clang-format off
#define SNBV_SERVICE_COUNTERS(C)                                                                                   \
  /* frames: ingest + mapping thread */                                                                           \
  C(std::uint64_t, frames_in, none, "frames accepted into the queue")                                             \
  C(std::uint64_t, frames_dropped_full, frames_dropped, "rule 1: dropped at arrival, every slot busy")             \
  C(std::uint64_t, frames_dropped_stale, frames_dropped,                                                          \
    "rule 2: older than `max_frame_age_s` when the mapping thread reached it")                                    \
  C(std::uint64_t, frames_rejected, none,                                                                          \
    "too large for the slots, no data, or refused by the labeller/integrator (bad pose, size, stamps)")           \
  C(std::uint64_t, frames_integrated, frames_integrated, "fused into the map")                                    \
  C(std::uint64_t, frames_dropped_no_pose, frames_dropped,                                                        \
    "rule 3 (`frame_pose.source: autopilot`): no autopilot pose at the stamp; = outside + gap")                   \
  C(std::uint64_t, frames_pose_outside, none,                                                                      \
    "stamp before the pose history, or after its newest sample once `wait_s` passed")                             \
  C(std::uint64_t, frames_pose_gap, none, "the pose samples around the stamp are over `max_gap_s` apart")         \
  C(std::size_t, frame_queue_high_water, none, "most frames waiting at once")                                     \
  C(std::size_t, frame_queue_capacity, none, "frame slots")                                                        \
  C(double, map_lock_wait_max_s, none, "longest the mapping thread waited for the map lock [s]")                  \
  /* map pool */                                                                                                   \
  C(std::size_t, map_blocks_in_use, none, "map pool blocks in use")                                               \
  C(std::size_t, map_blocks_capacity, none, "map pool blocks")                                                     \
  C(std::size_t, map_blocks_high_water, none, "most map pool blocks in use at once")                              \
  C(std::uint64_t, map_blocks_evicted, none, "blocks evicted by the pool-full policy")                            \
  C(std::uint64_t, map_blocks_refused, none, "blocks that could not be had (pool full, nothing evictable)")       \
  /* planning */                                                                                                   \
  C(std::uint64_t, plans, plans, "planning iterations")                                                            \
  C(std::uint64_t, plans_published, none, "trajectories handed to the control thread")                            \
  C(std::uint64_t, plans_hold, none, "plans that found nothing worth flying to (hold)")                           \
  C(std::uint64_t, plans_overrun, overruns, "plans past the budget: discarded, previous trajectory kept")         \
  C(double, plan_snapshot_max_s, none, "longest map snapshot (the planner's time under the map lock) [s]")        \
  /* control and link */                                                                                           \
  C(std::uint64_t, setpoints_sent, none, "trajectory setpoints given to the link")                                \
  C(std::uint64_t, hold_setpoints, none, "holds given to the link (no trajectory, stopping)")                     \
  C(std::uint64_t, setpoints_refused, none, "setpoints refused by the link (down, or holding after a recovery)")  \
  C(std::uint64_t, control_missed_periods, none, "control periods skipped because the thread woke late")          \
  C(LinkState, link_state, none, "autopilot link: down, up, holding, standby")                                    \
  C(std::uint64_t, link_losses, none, "autopilot link losses")                                                     \
  C(std::uint64_t, link_recoveries, none, "autopilot link recoveries")                                             \
  C(std::uint64_t, link_state_updates, none, "vehicle states received")                                            \
  C(std::uint64_t, link_control_losses, none, "the autopilot left GUIDED or disarmed while we flew")              \
  C(std::uint64_t, autopilot_reboots, none, "autopilot reboots, seen by its uptime / time_boot_ms going back")    \
  C(double, clock_offset_s, none, "autopilot clock minus ours now (TIMESYNC estimate) [s]")                      \
  C(double, clock_drift_ppm, none, "the autopilot clock's drift against ours [ppm]")                             \
  C(std::uint64_t, timesync_samples, none, "TIMESYNC answers used")                                                \
  C(std::uint64_t, timesync_rejected, none, "TIMESYNC answers refused (slow round trip, not ours)")               \
  C(std::uint64_t, timesync_resets, none, "the offset jumped (autopilot reboot): estimate restarted")              \
  C(std::uint64_t, stream_requests, none, "SET_MESSAGE_INTERVAL sent (first tries and retries)")                   \
  C(std::uint64_t, streams_stopped, none, "acknowledged streams that went silent (requested again)")               \
  C(std::uint64_t, failure_holds, none, "holds sent first on an onboard fault (a stuck thread)")                  \
  C(std::uint64_t, stale_plans, none, "trajectories made before the last hold, never flown")                      \
  C(std::uint64_t, bus_tx_dropped, none,                                                                           \
    "frames the link's transport dropped (CAN: ring full, retry timeout, errors; serial: ring full; UDP: no "     \
    "peer, socket full)")                                                                                          \
  C(std::size_t, bus_tx_high_water, none, "deepest the transport's TX queue has been (CAN frames; serial/UDP bytes)") \
  C(std::size_t, bus_rx_high_water, none, "deepest the transport's RX queue has been")                            \
  C(std::uint64_t, bus_reconnects, none,                                                                           \
    "emulated bus: times the port re-joined a restarted hub (serial: the device reopened; UDP: the peer "         \
    "learnt again)")                                                                                               \
  /* telemetry and health */                                                                                       \
  C(std::uint64_t, meshes, none, "meshes published")                                                               \
  C(std::uint64_t, meshes_skipped, none, "mesh copy steps put off: the map was busy (retried next cycle)")        \
  C(std::uint64_t, meshes_failed, none, "meshes dropped: their vectors could not grow (out of memory)")           \
  C(std::uint64_t, mesh_blocks_truncated, none, "block copies left out of the mesh: `mesh_max_blocks` reached")   \
  C(double, mesh_lock_hold_max_s, none, "longest map lock hold of one mesh copy step [s]")                       \
  C(std::uint64_t, watchdog_sent, none, "WATCHDOG=1 sent")                                                         \
  C(std::uint64_t, watchdog_withheld, none, "WATCHDOG=1 due but withheld: a thread was stuck")                    \
  C(std::uint64_t, log_dropped, none, "log records dropped (queue full)")
// clang-format on

namespace snbv {

#define SNBV_COUNTER_VALUE_(type, name, status, meaning) type name{};
/// The table's values, as one snapshot (ServiceCounters holds it with the per-thread parts).
struct ServiceCounterValues {
  SNBV_SERVICE_COUNTERS(SNBV_COUNTER_VALUE_)
};
#undef SNBV_COUNTER_VALUE_

/// Where the threads count: one atomic per row, each written by one thread (relaxed).
struct ServiceCounterCells {
#define SNBV_COUNTER_CELL_(type, name, status, meaning) std::atomic<type> name{};
  SNBV_SERVICE_COUNTERS(SNBV_COUNTER_CELL_)
#undef SNBV_COUNTER_CELL_

  /// Every cell, each value whole (the set may mix adjacent cycles). Any thread.
  void load(ServiceCounterValues& out) const noexcept {
#define SNBV_COUNTER_LOAD_(type, name, status, meaning) out.name = name.load(std::memory_order_relaxed);
    SNBV_SERVICE_COUNTERS(SNBV_COUNTER_LOAD_)
#undef SNBV_COUNTER_LOAD_
  }
};

/// The counters of the status message (onboard/dds/idl/snbv_ros2.idl, Status_): each the
/// sum of the rows that name it; a test checks these against the IDL's fields.
struct StatusCounters {
  std::uint64_t frames_integrated = 0;
  std::uint64_t frames_dropped = 0;
  std::uint64_t plans = 0;
  std::uint64_t overruns = 0;
  /// Rows sent nowhere: adding to it does nothing.
  struct Ignored {
    template <typename T>
    constexpr Ignored& operator+=(const T&) noexcept {
      return *this;
    }
  } none;
};

/// The status message's counters from a snapshot.
[[nodiscard]] StatusCounters statusCounters(const ServiceCounterValues& c) noexcept;

/// One row of the table, for the log line, the README check and tools.
struct CounterRow {
  const char* type;
  const char* name;
  const char* status;  ///< the StatusCounters field, or "none"
  const char* meaning;
};
inline constexpr CounterRow kServiceCounterRows[] = {
#define SNBV_COUNTER_ROW_(type, name, status, meaning) {#type, #name, #status, meaning},
    SNBV_SERVICE_COUNTERS(SNBV_COUNTER_ROW_)
#undef SNBV_COUNTER_ROW_
};

/// Writes "name value" pairs of every row, from row `*next` on, into `out` (NUL-terminated)
/// until the next would not fit; advances `*next`. Returns the characters written (0 when
/// all rows are done). No allocation (the log line, split over records of the logger's size).
std::size_t formatCounters(const ServiceCounterValues& c, std::size_t* next, char* out,
                           std::size_t size) noexcept;

}  // namespace snbv
