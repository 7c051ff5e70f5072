#pragma once
// What the service's four loops share (service.hpp: the topology): the connections
// between the threads, the map and its lock, the mission flags, the counter cells and the
// per-thread rows. Each loop keeps its own state in its own class (ingest_loop.hpp,
// planning_loop.hpp, control_loop.hpp, telemetry_loop.hpp); OnboardService::Impl
// (service.cpp) owns this and the loops. Inside onboard/service only.

#include <array>
#include <atomic>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "pi_mutex.hpp"
#include "snbv/service/counters.hpp"
#include "snbv/service/cycle_stats.hpp"
#include "snbv/service/frame_queue.hpp"
#include "snbv/service/health.hpp"
#include "snbv/service/latest.hpp"
#include "snbv/service/pipeline.hpp"
#include "snbv/service/service.hpp"

namespace snbv::service_detail {

inline constexpr const char* kComponent = "service";

/// The trajectory handed from planning to control (and telemetry).
struct ActivePlan {
  planning::Trajectory trajectory;
  TimePoint since{};        ///< the control thread flies sample(now − since)
  std::uint64_t epoch = 0;  ///< link recovery epoch the plan was made in
};

inline std::size_t index(ServiceThread t) noexcept {
  return static_cast<std::size_t>(t);
}

/// Raises `a` to `v` (one writer per cell).
template <typename T>
void storeMax(std::atomic<T>& a, T v) noexcept {
  if (v > a.load(std::memory_order_relaxed)) a.store(v, std::memory_order_relaxed);
}

struct ServiceState {
  ServiceState(const OnboardServiceConfig& c, const ServiceDeps& d);

  /// Name, CPU and priority of the calling thread from its row. Refusals are logged.
  bool configureThread(ServiceThread which) noexcept;
  void observe(ServiceThread t, CycleStage s) noexcept {
    if (deps.observer != nullptr) deps.observer->onCycle(t, s);
  }
  /// Fault injection: sleep (no pings) when a stall was requested for this thread.
  void maybeStall(ServiceThread t) noexcept;
  /// A periodic loop's wait: `next` advanced by `period` and waited for (false: the wait
  /// was cancelled, stop). A wake-up more than a period late restarts the schedule from
  /// `now`, adding the periods missed to `*missed` when given. Then the thread's ping and
  /// the fault-injection stall.
  [[nodiscard]] bool nextCycle(ServiceThread t, TimePoint& next, Duration period, TimePoint& now,
                               std::atomic<std::uint64_t>* missed = nullptr) noexcept;
  [[nodiscard]] ThreadHealth& healthOf(ServiceThread t) noexcept { return *health_of[index(t)]; }
  [[nodiscard]] CycleStats& cyclesOf(ServiceThread t) noexcept { return *cycles[index(t)]; }
  [[nodiscard]] MissionStatus status() const noexcept;
  [[nodiscard]] ServiceCounters counters() const noexcept;

  OnboardServiceConfig config;
  ServiceDeps deps;
  Clock& clock;
  Logger& log;
  std::vector<ClassId> targets;
  std::unique_ptr<OnboardPipeline> pipeline;
  std::size_t blocks_capacity = 0;  // the map pool's, fixed at create()
  PiMutex map_mutex;  // integrate() vs the planner's snapshot and the mesh copy (priority inheritance)
  FrameQueue frames;
  HealthMonitor health;
  std::array<ThreadHealth*, kServiceThreadCount> health_of{};
  std::array<ThreadConfig, kServiceThreadCount> thread_config{};
  std::array<std::unique_ptr<CycleStats>, kServiceThreadCount> cycles;
  std::array<std::atomic<bool>, kServiceThreadCount> priority_granted{};
  std::array<std::atomic<std::int64_t>, kServiceThreadCount> stall_ns{};
  Duration stall{};
  Duration control_period{};
  Duration telemetry_period{};
  Duration idle_wake{};  // the trigger-driven threads wake at least this often

  // Connections between the threads (none blocks its writer).
  Latest<VehicleState> state_to_planning;
  Latest<VehicleState> state_to_telemetry;
  Latest<ActivePlan> plan_to_control;
  Latest<ActivePlan> plan_to_telemetry;

  // Mission and stop flags.
  std::atomic<bool> stop_ingest{false};
  std::atomic<bool> stop_planning{false};
  std::atomic<bool> stop_all{false};
  std::atomic<bool> hold_requested{false};
  std::atomic<bool> hold_sent{false};
  std::atomic<bool> done{false};
  std::atomic<bool> holding{true};
  std::atomic<bool> ready{false};
  std::atomic<std::uint8_t> mode{static_cast<std::uint8_t>(planning::Mode::kSearch)};
  std::atomic<std::size_t> target_index{0};
  std::atomic<std::uint64_t> recovery_epoch{0};

  ServiceCounterCells cells;  // counters.hpp; link_state is also the planner's view of the link
};

}  // namespace snbv::service_detail
