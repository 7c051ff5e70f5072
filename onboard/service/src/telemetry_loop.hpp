#pragma once
// The telemetry thread: pose, path, status and counters to the sink, READY/STATUS/WATCHDOG
// to the service manager, the map mesh a slice per cycle, the log drained (service.hpp:
// the topology).

#include <memory>

#include "service_state.hpp"
#include "snbv/service/mesh_mirror.hpp"

namespace snbv::service_detail {

class TelemetryLoop {
 public:
  /// `mirror`: the mesh's copy of the map; null when mesh_period_s is 0.
  TelemetryLoop(ServiceState& s, std::unique_ptr<MeshMirror> mirror);
  /// The thread's body: until stop_all.
  void run() noexcept;

 private:
  /// READY=1 once; STATUS= when its text changes; the status to the sink.
  void reportStatus() noexcept;
  /// The map mesh, a slice per telemetry cycle until `slice_end`: first the copy of the
  /// changed blocks into the mirror, kMeshCopyBlocks per map lock hold (try_lock: a busy
  /// map is retried next cycle, counted), then the marching cubes on the mirror without
  /// the lock, kMeshBuildBlocks per step, then the sink.
  void meshStep(TimePoint slice_end) noexcept;

  ServiceState& s_;
  TelemetrySink& sink_;
  Notifier& notifier_;
  WatchdogFeeder watchdog_;
  std::unique_ptr<MeshMirror> mirror_;
  const Duration mesh_period_;
  const Duration mesh_slice_;
  TimePoint next_mesh_{};
  bool meshing_ = false;  // a mesh is under way: copying the map (copying_) or building it
  bool copying_ = false;
  char status_text_[160] = {};
  char last_text_[160] = {};
};

}  // namespace snbv::service_detail
