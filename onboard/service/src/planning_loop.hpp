#pragma once
// The planning thread: when the trajectory is about to end (or its period, a hold retry,
// a link recovery), a snapshot of the map under its lock, an NBV plan outside it, and the
// trajectory to the control thread (service.hpp: the topology).

#include "service_state.hpp"

namespace snbv::service_detail {

class PlanningLoop {
 public:
  explicit PlanningLoop(ServiceState& s);
  /// The thread's body: until stop_planning.
  void run() noexcept;

 private:
  /// True when a plan is due now (link, trajectory end, period, retry); `recovering`: the
  /// link holds after a recovery this loop has not answered yet (a plan is due then too).
  [[nodiscard]] bool planDue(TimePoint now, std::uint64_t epoch, bool& recovering) const noexcept;
  /// One plan: snapshot, plan, publish (or keep the previous trajectory, or hold).
  void plan(std::uint64_t epoch, bool recovering) noexcept;
  /// A hold (the planner found nothing): when to plan again; after a link recovery an
  /// empty trajectory lets the link accept goals again.
  void hold(const planning::PlanResult& r, TimePoint end, std::uint64_t epoch, bool recovering) noexcept;

  ServiceState& s_;
  const Duration budget_;
  const Duration lead_;
  const Duration retry_;
  const Duration period_;
  const Duration poll_;
  VehicleState state_{};
  bool has_state_ = false;
  bool has_plan_ = false;
  TimePoint plan_end_{};
  TimePoint last_plan_{};
  TimePoint retry_at_{};
  std::uint64_t planned_epoch_ = 0;
};

}  // namespace snbv::service_detail
