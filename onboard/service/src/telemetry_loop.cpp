#include "telemetry_loop.hpp"

#include <cstring>
#include <mutex>
#include <new>

namespace snbv::service_detail {

TelemetryLoop::TelemetryLoop(ServiceState& s, std::unique_ptr<MeshMirror> mirror)
    : s_(s),
      sink_(*s.deps.telemetry),
      notifier_(*s.deps.notifier),
      watchdog_(*s.deps.notifier, s.health, s.deps.watchdog_interval),
      mirror_(std::move(mirror)),
      mesh_period_(fromSeconds(s.config.service.mesh_period_s)),
      mesh_slice_(fromSeconds(s.config.service.mesh_slice_s)) {}

void TelemetryLoop::run() noexcept {
  s_.configureThread(ServiceThread::kTelemetry);
  ThreadHealth& h = s_.healthOf(ServiceThread::kTelemetry);
  const Duration period = s_.telemetry_period;
  TimePoint next = s_.clock.now();
  next_mesh_ = next + mesh_period_;
  TimePoint now{};
  while (!s_.stop_all.load(std::memory_order_acquire) &&
         s_.nextCycle(ServiceThread::kTelemetry, next, period, now)) {
    s_.observe(ServiceThread::kTelemetry, CycleStage::kBegin);
    const TimePoint start = s_.clock.now();

    if (s_.state_to_telemetry.take()) sink_.pose(s_.state_to_telemetry.front());
    if (s_.plan_to_telemetry.take())
      sink_.path(s_.plan_to_telemetry.front().trajectory, s_.plan_to_telemetry.front().since);
    reportStatus();
    watchdog_.tick(now);
    s_.cells.watchdog_sent.store(watchdog_.sent(), std::memory_order_relaxed);
    s_.cells.watchdog_withheld.store(watchdog_.withheld(), std::memory_order_relaxed);
    sink_.counters(s_.counters());
    if (mirror_ != nullptr) {
      if (!meshing_ && now >= next_mesh_) meshing_ = copying_ = true;
      if (meshing_) {
        meshStep(start + mesh_slice_);
        if (!meshing_) next_mesh_ = now + mesh_period_;
      }
    }
    s_.log.drain(256);
    s_.cyclesOf(ServiceThread::kTelemetry).record(s_.clock.now() - start);
    s_.observe(ServiceThread::kTelemetry, CycleStage::kEnd);
  }
  h.ping(s_.clock.now());
}

void TelemetryLoop::reportStatus() noexcept {
  if (!s_.ready.load(std::memory_order_relaxed)) {
    // READY=1: the service is up (maps since create(), every thread running). The
    // autopilot may boot later (bench, slow boot): its state goes in STATUS= and the
    // counters, and the watchdog is fed all the same.
    notifier_.ready();
    s_.ready.store(true, std::memory_order_relaxed);
    s_.log.log(LogLevel::kInfo, kComponent, "ready: service up, maps of %zu blocks, autopilot link %s",
               s_.blocks_capacity, toString(s_.cells.link_state.load(std::memory_order_relaxed)));
  }
  const MissionStatus ms = s_.status();
  sink_.status(ms);
  formatStatus(ms, status_text_, sizeof status_text_);
  if (std::strcmp(status_text_, last_text_) != 0) {
    notifier_.status(status_text_);
    std::memcpy(last_text_, status_text_, sizeof last_text_);
  }
}

void TelemetryLoop::meshStep(TimePoint slice_end) noexcept {
  constexpr int kMeshCopyBlocks = 64;  // ~0.5 MB copied per hold (n = 8)
  constexpr int kMeshBuildBlocks = 8;
  ServiceCounterCells& c = s_.cells;
  do {
    if (copying_) {
      std::unique_lock<PiMutex> lock(s_.map_mutex, std::try_to_lock);
      if (!lock.owns_lock()) {
        c.meshes_skipped.fetch_add(1, std::memory_order_relaxed);
        return;
      }
      const TimePoint locked = s_.clock.now();
      const bool complete = mirror_->sync(s_.pipeline->map(), kMeshCopyBlocks);
      lock.unlock();
      storeMax(c.mesh_lock_hold_max_s, toSeconds(s_.clock.now() - locked));
      copying_ = !complete;
    } else {
      bool built = false;
      try {
        built = mirror_->build(kMeshBuildBlocks);
      } catch (const std::bad_alloc&) {  // the mesh vectors could not grow: drop this mesh
        c.meshes_failed.fetch_add(1, std::memory_order_relaxed);
        meshing_ = false;
        return;
      }
      if (built) {
        sink_.mesh(mirror_->mesh());
        c.meshes.fetch_add(1, std::memory_order_relaxed);
        c.mesh_blocks_truncated.store(mirror_->blocksTruncated(), std::memory_order_relaxed);
        meshing_ = false;
        return;
      }
    }
  } while (s_.clock.now() < slice_end);
}

}  // namespace snbv::service_detail
