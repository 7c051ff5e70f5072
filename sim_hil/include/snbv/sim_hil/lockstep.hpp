#pragma once
/// Lockstep SIL loop: simulated time (a `ManualClock`) advances only when the onboard side
/// has finished the work due at that instant. The loop integrates the vehicle dynamics,
/// renders camera frames at the camera rate, asks for setpoints at the control rate, runs
/// the planner when it wants to plan and charges its measured compute time to simulated
/// time: the plan takes effect `compute_time_scale × measured` later, while the vehicle
/// keeps flying the previous setpoints, so a slow planner pays for it in the results.
/// The collision monitor and the limit report watch every dynamics step.
///
/// Deterministic: with a deterministic compute timer (or scale 0) and the same seed, two
/// runs give bit-identical states, frames and events. With the measured CPU time the
/// plan's effective times vary with the machine, as a real-time run does.
///
/// One thread: the loop calls the onboard side synchronously.

#include <cstdint>
#include <memory>

#include "snbv/common/clock.hpp"
#include "snbv/msgs/vehicle.hpp"
#include "snbv/sim_hil/camera.hpp"
#include "snbv/sim_hil/collision.hpp"
#include "snbv/sim_hil/vehicle_dynamics.hpp"

namespace snbv::sim {

/// The onboard stack as the loop sees it. Every call returns when its work is done;
/// simulated time stands still meanwhile.
class OnboardSide {
 public:
  virtual ~OnboardSide() = default;
  /// A camera frame captured at frame.depth.stamp with the vehicle in `state`.
  virtual void onFrame(const SimFrame& frame, const VehicleState& state) = 0;
  /// The setpoint to fly now (control rate).
  virtual Setpoint onControl(const VehicleState& state) = 0;
  /// Whether the planner wants to start a plan now (no plan is in flight).
  virtual bool planDue(TimePoint now) = 0;
  /// Plans (the compute time of this call is measured and charged).
  virtual void plan(TimePoint now) = 0;
  /// The plan computed by the last plan() takes effect now.
  virtual void planReady(TimePoint now) = 0;
};

/// Measures the compute time of one plan() call.
class ComputeTimer {
 public:
  virtual ~ComputeTimer() = default;
  virtual void start() noexcept = 0;
  [[nodiscard]] virtual Duration stop() noexcept = 0;
};

/// CPU time of the calling thread (CLOCK_THREAD_CPUTIME_ID) as a Clock: the clock of the
/// planner's anytime deadline (rrt.max_time_s) and its timings in SIL runs that charge
/// compute, so that a plan is cut after the same CPU time that is charged to the flight,
/// however many other processes share the cores. On a wall clock a loaded machine cut
/// plans short (kitchen search plans at 106 of 120 views, the tree at 13 nodes) and the
/// same seed flew differently with the load. Each thread reads its own time: for deadlines
/// and durations measured within one thread. Nothing can wait on it: waitUntil() returns at
/// once, true only if the time has been reached.
class ThreadCpuClock final : public Clock {
 public:
  [[nodiscard]] TimePoint now() const noexcept override;
  bool waitUntil(TimePoint t) noexcept override { return now() >= t; }
  void cancelWaits() noexcept override {}
  void resetCancel() noexcept override {}
};

/// CPU time of the calling thread: what the planner used, independent of other processes
/// competing for the cores.
class ThreadCpuTimer final : public ComputeTimer {
 public:
  void start() noexcept override;
  [[nodiscard]] Duration stop() noexcept override;

 private:
  ThreadCpuClock clock_;
  TimePoint start_{};
};

/// Always the same duration: deterministic runs and tests.
class FixedCostTimer final : public ComputeTimer {
 public:
  explicit FixedCostTimer(Duration cost) noexcept : cost_(cost) {}
  void start() noexcept override {}
  [[nodiscard]] Duration stop() noexcept override { return cost_; }

 private:
  Duration cost_;
};

struct LockstepConfig {
  double camera_rate_hz = 15.0;     ///< depth + label frames
  double control_rate_hz = 50.0;    ///< setpoint stream
  double compute_time_scale = 1.0;  ///< planner compute time charged to sim time (MissionConfig)
  double duration_s = 300.0;        ///< simulated time limit
  double body_radius_m = 0.3;       ///< collision sphere
};

struct LockstepStats {
  std::uint64_t frames = 0;
  std::uint64_t control_ticks = 0;
  std::uint64_t plans = 0;
  Duration compute_measured{0};  ///< total of the timer's measurements
  Duration compute_charged{0};   ///< total charged to simulated time
  std::uint64_t render_failures = 0;
};

class LockstepLoop {
 public:
  /// `clock` is the ManualClock the onboard side reads; it is set to the vehicle's time.
  /// The references must outlive the loop. Allocates one frame at construction.
  LockstepLoop(const LockstepConfig& config, ManualClock& clock, VehicleDynamics& vehicle, SimCamera& camera,
               CollisionMonitor& collisions, ComputeTimer& timer);

  /// Runs until `duration_s` of simulated time (from the clock's epoch). No heap allocation
  /// of its own in the loop (the onboard side may allocate in its callbacks).
  void run(OnboardSide& onboard);
  /// Runs for `duration` more simulated time (for stepping in tests and tools).
  void runFor(OnboardSide& onboard, Duration duration);

  [[nodiscard]] const LockstepStats& stats() const noexcept { return stats_; }
  [[nodiscard]] const SimFrame& lastFrame() const noexcept { return frame_; }
  [[nodiscard]] TimePoint now() const noexcept { return clock_.now(); }

 private:
  LockstepConfig config_;
  ManualClock& clock_;
  VehicleDynamics& vehicle_;
  SimCamera& camera_;
  CollisionMonitor& collisions_;
  ComputeTimer& timer_;
  SimFrame frame_;
  Duration camera_period_, control_period_;
  TimePoint next_frame_, next_control_, plan_ready_at_;
  bool plan_in_flight_ = false;
  LockstepStats stats_;
};

}  // namespace snbv::sim
