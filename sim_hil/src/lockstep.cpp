#include "snbv/sim_hil/lockstep.hpp"

#include <time.h>

#include <algorithm>

namespace snbv::sim {

TimePoint ThreadCpuClock::now() const noexcept {
  timespec ts{};
  ::clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return TimePoint(Duration(static_cast<std::int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec));
}

void ThreadCpuTimer::start() noexcept {
  start_ = clock_.now();
}

Duration ThreadCpuTimer::stop() noexcept {
  return clock_.now() - start_;
}

LockstepLoop::LockstepLoop(const LockstepConfig& config, ManualClock& clock, VehicleDynamics& vehicle,
                           SimCamera& camera, CollisionMonitor& collisions, ComputeTimer& timer)
    : config_(config),
      clock_(clock),
      vehicle_(vehicle),
      camera_(camera),
      collisions_(collisions),
      timer_(timer),
      frame_(camera.makeFrame()),
      camera_period_(fromSeconds(1.0 / std::max(config.camera_rate_hz, 1e-3))),
      control_period_(fromSeconds(1.0 / std::max(config.control_rate_hz, 1e-3))),
      next_frame_(vehicle.state().stamp),
      next_control_(vehicle.state().stamp) {
  clock_.advanceTo(vehicle.state().stamp);
}

void LockstepLoop::run(OnboardSide& onboard) {
  runFor(onboard, fromSeconds(config_.duration_s) - (vehicle_.state().stamp - TimePoint{}));
}

void LockstepLoop::runFor(OnboardSide& onboard, Duration duration) {
  const TimePoint end = vehicle_.state().stamp + duration;
  while (vehicle_.state().stamp < end) {
    // Advance the world to the next instant at which the onboard side has work, one
    // dynamics step at a time (each watched by the collision monitor).
    TimePoint next = std::min({next_frame_, next_control_, end});
    if (plan_in_flight_) next = std::min(next, plan_ready_at_);
    while (vehicle_.state().stamp < next) {
      vehicle_.step();
      collisions_.check(vehicle_.state().stamp, vehicle_.state().p_W_B, vehicle_.state().v_W);
    }
    const TimePoint now = vehicle_.state().stamp;
    clock_.advanceTo(now);
    const VehicleState& state = vehicle_.state();

    if (plan_in_flight_ && now >= plan_ready_at_) {
      plan_in_flight_ = false;
      onboard.planReady(now);
    }
    if (now >= next_frame_) {
      frame_.frame_index = stats_.frames;
      if (camera_.render(vehicle_.T_W_C(), now, frame_).isOk()) {
        onboard.onFrame(frame_, state);
      } else {
        ++stats_.render_failures;
      }
      ++stats_.frames;
      next_frame_ += camera_period_;
    }
    if (now >= next_control_) {
      vehicle_.setSetpoint(onboard.onControl(state));
      ++stats_.control_ticks;
      next_control_ += control_period_;
      if (!plan_in_flight_ && onboard.planDue(now)) {
        timer_.start();
        onboard.plan(now);
        const Duration measured = timer_.stop();
        const auto charged = std::chrono::duration_cast<Duration>(std::chrono::duration<double, std::nano>(
            static_cast<double>(measured.count()) * config_.compute_time_scale));
        stats_.compute_measured += measured;
        stats_.compute_charged += charged;
        ++stats_.plans;
        if (charged <= Duration::zero()) {
          onboard.planReady(now);
        } else {
          plan_in_flight_ = true;
          // Ready on a dynamics step boundary, so that runs stay on one time grid.
          const Duration step = vehicle_.stepDuration();
          plan_ready_at_ = now + ((charged + step - Duration(1)) / step) * step;
        }
      }
    }
  }
}

}  // namespace snbv::sim
