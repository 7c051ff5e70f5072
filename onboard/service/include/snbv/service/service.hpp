#pragma once
/// OnboardService: the onboard system's threads, queues and connections, all created here
/// (the topology table below), running the OnboardPipeline's stages and the AutopilotLink.
///
///  thread     trigger                         budget (config)  does
///  ---------  ------------------------------  ---------------  ---------------------------------------------
///  ingest     frame arrives (FrameQueue)      ingest.budget    label (depth segments ∩ masks) + integrate
///  planning   trajectory ends (replan_lead_s) planning.budget  snapshot of the map, NBV plan, trajectory
///             or period_s, hold retry
///  control    period (= setpoint period)      control.budget   AutopilotLink::spinOnce, sample the active
///                                                              trajectory, setpoint or hold to the link
///  telemetry  period                          telemetry.budget pose/path/status/counters/mesh to the sink,
///                                                              READY/STATUS/WATCHDOG, log drain
///
/// Connections (all fixed at start-up, none blocks its writer):
///   pushFrame() ──FrameQueue(frame_queue_depth+1 slots)──▶ ingest   (drop rules: frame_queue.hpp)
///   control ──Latest<VehicleState>──▶ planning, telemetry
///   planning ──Latest<trajectory>──▶ control (never waits on the planner), telemetry
///   map: owned by ingest; the planner and the mesh read it under the map mutex (the planner
///        copies what it needs in a snapshot and plans outside the lock).
/// A plan past its budget is discarded and counted: the control loop keeps flying the
/// previous trajectory (and then holds at its end). Each thread sets its name, CPU
/// affinity and priority from config at its start; a refused priority is logged, not fatal.
///
/// Health: every thread pings its ThreadHealth at least every stall_timeout_s / 4; the
/// telemetry thread feeds the systemd watchdog (WatchdogFeeder) only while all are alive.
///
/// Memory: every buffer is sized at create() from the config (maps, planner, frame slots,
/// link rings). After warm-up, the mapping stage and the control thread allocate nothing;
/// the labeller's OpenCV connected components and the planner's OMPL tree do (bounded,
/// measured: README).

#include <array>
#include <atomic>
#include <cstdint>
#include <memory>
#include <string>

#include "snbv/common/clock.hpp"
#include "snbv/common/logger.hpp"
#include "snbv/common/status.hpp"
#include "snbv/firmware_bridge/can_bus.hpp"
#include "snbv/firmware_bridge/link_transport.hpp"
#include "snbv/msgs/frames.hpp"
#include "snbv/service/notifier.hpp"
#include "snbv/service/onboard_config.hpp"
#include "snbv/service/telemetry.hpp"

namespace snbv {

/// Test and benchmark hook: called on the named thread at the stages of each work cycle.
/// Must not block or allocate.
enum class CycleStage : std::uint8_t {
  kBegin,     ///< a work cycle starts (frame popped, plan due, period reached)
  kLabelled,  ///< ingest only: labelling done, integration next
  kEnd,       ///< the cycle's work is done (recorded in its CycleStats)
};
class CycleObserver {
 public:
  virtual ~CycleObserver() = default;
  virtual void onCycle(ServiceThread thread, CycleStage stage) noexcept = 0;
};

/// What the service needs from outside; every reference outlives the service.
struct ServiceDeps {
  Clock* clock = nullptr;        ///< time for every loop (SteadyClock on the vehicle); its waits are
                                 ///< cancelled at stop(): give the service a clock of its own
  CanBus* bus = nullptr;         ///< the autopilot link's CAN bus, opened (DroneCAN), or:
  Notifier* notifier = nullptr;  ///< sd_notify (READY/STATUS/WATCHDOG/STOPPING)
  TelemetrySink* telemetry = nullptr;
  Logger* log = nullptr;
  Duration watchdog_interval{};       ///< WATCHDOG_USEC (zero: not fed)
  CycleObserver* observer = nullptr;  ///< optional
  LinkTransport* transport =
      nullptr;  ///< the link's transport, opened (serial, UDP); when set `bus` is unused
};

class OnboardService {
 public:
  /// Builds the pipeline (maps, planner, labeller), the link and the frame slots, and
  /// loads the map snapshot from state_dir when load_snapshot is set and one exists
  /// (a snapshot that fails its checks is logged and ignored). Start-up only (allocates).
  /// kInvalidArgument for missing dependencies or unknown targets; the pipeline's errors.
  [[nodiscard]] static Result<std::unique_ptr<OnboardService>> create(const OnboardServiceConfig& config,
                                                                      const ServiceDeps& deps);
  ~OnboardService();  ///< stops and joins the threads (no snapshot)
  OnboardService(const OnboardService&) = delete;
  OnboardService& operator=(const OnboardService&) = delete;

  /// Starts the four threads. kInternal if a thread cannot be created. Once only.
  [[nodiscard]] Status start();

  /// The frame input seam (the DDS subscriber or the in-process SIL; one producer thread).
  /// Copies the frame into a free slot; false when it was dropped (queue full) or rejected
  /// (too large, null data) — both counted. O(pixels), allocation-free, never blocks.
  bool pushFrame(const DepthImage& depth, const InstanceMasks& masks) noexcept;

  /// The SIGTERM/SIGINT sequence, from the main thread: hold (the control thread streams a
  /// hold at the current pose), stop planning, stop ingest, save the map snapshot
  /// atomically into state_dir (save_snapshot), send STOPPING=1, stop control and
  /// telemetry. Returns the snapshot's status (Ok when not saving). Bounded by the map
  /// size (the save) plus a few periods.
  [[nodiscard]] Status shutdown() noexcept;
  /// Stops and joins every thread without saving (idempotent).
  void stop() noexcept;

  /// Any thread; each value whole, the set may mix adjacent cycles.
  [[nodiscard]] ServiceCounters counters() const noexcept;
  [[nodiscard]] MissionStatus status() const noexcept;
  /// True once the planner reported every target acquired (the vehicle holds).
  [[nodiscard]] bool missionDone() const noexcept;
  /// state_dir/snapshot_file.
  [[nodiscard]] const std::string& snapshotPath() const noexcept;
  /// Blocks from the map snapshot loaded at create() (0 when none).
  [[nodiscard]] std::size_t loadedBlocks() const noexcept;

  /// Fault injection (tests): `thread` stops pinging and working for `duration` at its
  /// next cycle, as a stuck thread would.
  void injectStall(ServiceThread thread, Duration duration) noexcept;

 private:
  struct Impl;
  explicit OnboardService(std::unique_ptr<Impl> impl) noexcept;
  std::unique_ptr<Impl> impl_;
};

/// Path of the map snapshot for `config`: state_dir/snapshot_file.
[[nodiscard]] std::string snapshotPath(const ServiceConfig& config);

}  // namespace snbv
