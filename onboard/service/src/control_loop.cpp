#include "control_loop.hpp"

#include <cmath>
#include <cstdio>

#include "snbv/firmware_bridge/dronecan_node.hpp"
#include "snbv/service/shutdown_signal.hpp"

namespace snbv::service_detail {

namespace {

double yawOf(const VehicleState& s) noexcept {
  const Eigen::Vector3d x_B = s.q_W_B * Eigen::Vector3d::UnitX();
  return std::atan2(x_B.y(), x_B.x());
}

}  // namespace

ControlLoop::ControlLoop(ServiceState& s, PoseSampleSink* pose_sink)
    : s_(s),
      can_transport_(s.deps.transport != nullptr
                         ? nullptr
                         : std::make_unique<DroneCanTransport>(s.config.link, *s.deps.bus)),
      link_(s.config.link, s.deps.transport != nullptr ? *s.deps.transport : *can_transport_, *s.deps.clock),
      last_mode_(s.mode.load(std::memory_order_relaxed)),
      last_target_(s.target_index.load(std::memory_order_relaxed)) {
  if (pose_sink != nullptr) link_.setPoseSampleSink(pose_sink);
}

void ControlLoop::run() noexcept {
  s_.configureThread(ServiceThread::kControl);
  keepFatalSignalsOffThisThread();  // a SIGQUIT/SIGABRT is handled elsewhere while this thread holds
  ThreadHealth& h = s_.healthOf(ServiceThread::kControl);
  last_mode_ = s_.mode.load(std::memory_order_relaxed);
  last_target_ = s_.target_index.load(std::memory_order_relaxed);
  const Duration period = s_.control_period;
  TimePoint next = s_.clock.now();
  TimePoint now{};
  while (!s_.stop_all.load(std::memory_order_acquire) &&
         s_.nextCycle(ServiceThread::kControl, next, period, now, &s_.cells.control_missed_periods)) {
    s_.observe(ServiceThread::kControl, CycleStage::kBegin);
    const TimePoint start = s_.clock.now();
    const LinkState ls = spinLink();
    takePlan(ls);
    superviseHealth(now);
    announce();
    fly(now);
    storeLinkCounters(now);
    s_.cyclesOf(ServiceThread::kControl).record(s_.clock.now() - start);
    s_.observe(ServiceThread::kControl, CycleStage::kEnd);
  }
  h.ping(s_.clock.now());
}

LinkState ControlLoop::spinLink() noexcept {
  link_.spinOnce();
  const LinkState ls = link_.state();
  if (ls == LinkState::kHolding && previous_ != LinkState::kHolding) {
    epoch_ = s_.recovery_epoch.fetch_add(1, std::memory_order_acq_rel) + 1;
    active_ = nullptr;  // the link holds; the old trajectory no longer starts from here
  }
  previous_ = ls;
  s_.cells.link_state.store(ls, std::memory_order_relaxed);
  if (link_.vehicleState(state_)) {
    has_state_ = true;
    s_.state_to_planning.publish(state_);
    s_.state_to_telemetry.publish(state_);
  }
  if (ls == LinkState::kStandby) {
    active_ = nullptr;  // the pilot flies: the trajectory stops here, never resumes
    has_hold_ = false;
  }
  return ls;
}

void ControlLoop::takePlan(LinkState ls) noexcept {
  if (!s_.plan_to_control.take()) return;
  const ActivePlan& p = s_.plan_to_control.front();
  if (p.epoch != epoch_) {
    s_.cells.stale_plans.fetch_add(1, std::memory_order_relaxed);  // made before the last hold
    return;
  }
  if (ls == LinkState::kHolding) link_.resumeAfterRecovery();
  active_ = p.trajectory.empty() ? nullptr : &p;
  if (active_ == nullptr) has_hold_ = false;
}

void ControlLoop::superviseHealth(TimePoint now) noexcept {
  const bool faulty = !s_.health.allAlive(now);
  if (faulty && !failure_hold_) {
    failure_hold_ = true;
    active_ = nullptr;
    has_hold_ = false;
    (void)link_.holdNow();
    link_.setServiceHealth(dronecan::NodeStatus::kError);
    link_.statusText(mavlink::kSevCritical, "snbv: onboard fault, holding");
  } else if (!faulty && failure_hold_) {
    failure_hold_ = false;
    link_.setServiceHealth(dronecan::NodeStatus::kOk);
  }
  if (failure_hold_) active_ = nullptr;
}

void ControlLoop::fly(TimePoint now) noexcept {
  const bool fatal = fatalSignalPending() != 0;  // dying of SIGQUIT/SIGABRT: hold first
  const bool stopping = s_.hold_requested.load(std::memory_order_acquire) || fatal;
  if (stopping && active_ != nullptr) {
    active_ = nullptr;
    has_hold_ = false;
  }
  if (active_ != nullptr) {
    const double t_s = toSeconds(now - active_->since);
    if (t_s >= active_->trajectory.duration_s()) {
      // Flown to its end: hold at its last viewpoint (where the planner will plan from).
      hold_ = active_->trajectory.sample(active_->trajectory.duration_s(), now);
      hold_.v_W.setZero();
      hold_.a_W.setZero();
      hold_.yaw_rate_radps = 0.0;
      has_hold_ = true;
      active_ = nullptr;
    } else {
      send(active_->trajectory.sample(t_s, now), false);
    }
  }
  if (active_ == nullptr && has_state_) {
    if (!has_hold_) {  // hold where the vehicle is
      hold_ = Setpoint{};
      hold_.p_W = state_.p_W_B;
      hold_.yaw_rad = yawOf(state_);
      has_hold_ = true;
    }
    hold_.stamp = now;
    send(hold_, true);
    if (stopping) s_.hold_sent.store(true, std::memory_order_release);
    if (fatal) acknowledgeFatalHold();
  }
  s_.holding.store(active_ == nullptr, std::memory_order_relaxed);
}

void ControlLoop::storeLinkCounters(TimePoint now) noexcept {
  ServiceCounterCells& c = s_.cells;
  constexpr auto relaxed = std::memory_order_relaxed;
  const LinkStats& l = link_.stats();
  c.link_control_losses.store(l.control_losses, relaxed);
  c.autopilot_reboots.store(l.autopilot_reboots, relaxed);
  c.stream_requests.store(l.stream_requests_sent, relaxed);
  c.streams_stopped.store(l.streams_stopped, relaxed);
  c.failure_holds.store(l.failure_holds, relaxed);
  c.link_losses.store(l.link_losses, relaxed);
  c.link_recoveries.store(l.recoveries, relaxed);
  c.link_state_updates.store(l.state_updates, relaxed);
  const TimeSyncStats ts = link_.timeSync().stats(now);
  c.clock_offset_s.store(ts.offset_s, relaxed);
  c.clock_drift_ppm.store(ts.drift_ppm, relaxed);
  c.timesync_samples.store(ts.samples, relaxed);
  c.timesync_rejected.store(ts.rejected_rtt + ts.rejected_unmatched, relaxed);
  c.timesync_resets.store(ts.resets, relaxed);
  const TransportStats b = link_.transport().stats();
  c.bus_tx_dropped.store(b.tx_dropped, relaxed);
  c.bus_tx_high_water.store(b.tx_high_water, relaxed);
  c.bus_rx_high_water.store(b.rx_high_water, relaxed);
  c.bus_reconnects.store(b.reconnects, relaxed);
}

void ControlLoop::announce() noexcept {
  const std::uint8_t m = s_.mode.load(std::memory_order_relaxed);
  const std::size_t k = s_.target_index.load(std::memory_order_relaxed);
  if (m == last_mode_ && k == last_target_) return;
  char text[51];
  const auto pm = static_cast<planning::Mode>(m);
  if (pm == planning::Mode::kDone) {
    std::snprintf(text, sizeof text, "snbv: acquisition done, %zu targets", s_.targets.size());
  } else if (k != last_target_) {
    std::snprintf(text, sizeof text, "snbv: target %zu acquired", last_target_ + 1);
  } else {
    std::snprintf(text, sizeof text, "snbv: %s, target %zu", toString(pm), k + 1);
  }
  link_.statusText(mavlink::kSevInfo, text);
  last_mode_ = m;
  last_target_ = k;
}

void ControlLoop::send(const Setpoint& sp, bool is_hold) noexcept {
  if (link_.setSetpoint(sp).isOk()) {
    (is_hold ? s_.cells.hold_setpoints : s_.cells.setpoints_sent).fetch_add(1, std::memory_order_relaxed);
  } else {
    s_.cells.setpoints_refused.fetch_add(1, std::memory_order_relaxed);
  }
}

}  // namespace snbv::service_detail
