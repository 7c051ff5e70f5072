#include "planning_loop.hpp"

#include <algorithm>
#include <mutex>

namespace snbv::service_detail {

PlanningLoop::PlanningLoop(ServiceState& s)
    : s_(s),
      budget_(fromSeconds(s.thread_config[index(ServiceThread::kPlanning)].budget_s)),
      lead_(fromSeconds(s.config.service.replan_lead_s)),
      retry_(fromSeconds(s.config.service.hold_retry_s)),
      period_(fromSeconds(s.thread_config[index(ServiceThread::kPlanning)].period_s)),
      poll_(std::min(s.control_period, Duration(std::chrono::milliseconds(10)))) {}

void PlanningLoop::run() noexcept {
  s_.configureThread(ServiceThread::kPlanning);
  ThreadHealth& h = s_.healthOf(ServiceThread::kPlanning);
  TimePoint next = s_.clock.now();
  TimePoint now{};
  while (!s_.stop_planning.load(std::memory_order_acquire) &&
         s_.nextCycle(ServiceThread::kPlanning, next, poll_, now)) {
    if (s_.state_to_planning.take()) {
      state_ = s_.state_to_planning.front();
      has_state_ = true;
    }
    if (!has_state_ || s_.done.load(std::memory_order_relaxed) ||
        s_.hold_requested.load(std::memory_order_relaxed)) {
      continue;
    }
    const std::uint64_t epoch = s_.recovery_epoch.load(std::memory_order_acquire);
    bool recovering = false;
    if (planDue(now, epoch, recovering)) plan(epoch, recovering);
  }
  h.ping(s_.clock.now());
}

bool PlanningLoop::planDue(TimePoint now, std::uint64_t epoch, bool& recovering) const noexcept {
  const LinkState ls = s_.cells.link_state.load(std::memory_order_relaxed);
  // Paused while out of contact or while the autopilot is not armed in GUIDED (the
  // pilot flies): back in GUIDED the link holds and the plan starts from that pose.
  if (ls == LinkState::kDown || ls == LinkState::kStandby) return false;
  recovering = ls == LinkState::kHolding && epoch != planned_epoch_;
  const bool trajectory_ending = !has_plan_ || now + lead_ >= plan_end_;
  const bool period_due = period_ > Duration::zero() && now - last_plan_ >= period_;
  return recovering || ((trajectory_ending || period_due) && now >= retry_at_);
}

void PlanningLoop::plan(std::uint64_t epoch, bool recovering) noexcept {
  ServiceCounterCells& c = s_.cells;
  s_.observe(ServiceThread::kPlanning, CycleStage::kBegin);
  const TimePoint start = s_.clock.now();
  const Deadline deadline(s_.clock, start + budget_);
  {
    // The only map access of planning: the snapshot, under the map lock.
    std::lock_guard<PiMutex> lock(s_.map_mutex);
    s_.pipeline->snapshot();
  }
  storeMax(c.plan_snapshot_max_s, toSeconds(s_.clock.now() - start));
  const planning::PlanResult& r = s_.pipeline->planOnSnapshot(state_, deadline);
  const TimePoint end = s_.clock.now();
  const Duration took = end - start;
  s_.cyclesOf(ServiceThread::kPlanning).record(took);
  c.plans.fetch_add(1, std::memory_order_relaxed);
  last_plan_ = end;
  s_.mode.store(static_cast<std::uint8_t>(r.mode), std::memory_order_relaxed);
  s_.target_index.store(r.target_index, std::memory_order_relaxed);
  if (r.mode == planning::Mode::kDone) s_.done.store(true, std::memory_order_relaxed);
  if (r.overrun || took > budget_) {
    // Keep the previous safe trajectory: the control thread flies it to its end, then holds.
    c.plans_overrun.fetch_add(1, std::memory_order_relaxed);
    retry_at_ = end;
  } else if (!r.trajectory.empty() && r.trajectory.duration_s() > 0.0) {
    ActivePlan& back = s_.plan_to_control.back();
    back.trajectory = r.trajectory;
    back.since = end;
    back.epoch = epoch;
    s_.plan_to_control.publish();
    s_.plan_to_telemetry.publish(back);
    c.plans_published.fetch_add(1, std::memory_order_relaxed);
    has_plan_ = true;
    plan_end_ = end + fromSeconds(r.trajectory.duration_s());
    planned_epoch_ = epoch;
  } else {
    hold(r, end, epoch, recovering);
  }
  s_.observe(ServiceThread::kPlanning, CycleStage::kEnd);
}

void PlanningLoop::hold(const planning::PlanResult& r, TimePoint end, std::uint64_t epoch,
                        bool recovering) noexcept {
  s_.cells.plans_hold.fetch_add(1, std::memory_order_relaxed);
  // The planner holds once after the target changes (its snapshot was of the old
  // target): plan again at once with a fresh snapshot; otherwise wait a little.
  retry_at_ = r.event == planning::StrategyEvent::kTargetAcquired ? end : end + retry_;
  has_plan_ = false;
  // A hold is an answer too: after a link recovery it lets the link accept goals.
  if (recovering) {
    ActivePlan& back = s_.plan_to_control.back();
    back.trajectory = planning::Trajectory{};
    back.since = end;
    back.epoch = epoch;
    s_.plan_to_control.publish();
    planned_epoch_ = epoch;
  }
}

}  // namespace snbv::service_detail
