// The service topology: every thread, queue and connection of snbv_onboard (service.hpp).
#include "snbv/service/service.hpp"

#include <pthread.h>
#include <sched.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <mutex>
#include <new>
#include <thread>
#include <vector>

#include "pi_mutex.hpp"
#include "snbv/firmware_bridge/autopilot_link.hpp"
#include "snbv/firmware_bridge/dronecan_node.hpp"
#include "snbv/firmware_bridge/dronecan_transport.hpp"
#include "snbv/firmware_bridge/pose_history.hpp"
#include "snbv/msgs/coco.hpp"
#include "snbv/perception/depth_segmenter.hpp"
#include "snbv/service/cycle_stats.hpp"
#include "snbv/service/frame_queue.hpp"
#include "snbv/service/health.hpp"
#include "snbv/service/latest.hpp"
#include "snbv/service/mesh_mirror.hpp"
#include "snbv/service/pipeline.hpp"
#include "snbv/service/shutdown_signal.hpp"
#include "snbv/service/state_dir.hpp"

namespace snbv {

namespace {

constexpr const char* kComponent = "service";

/// The trajectory handed from planning to control (and telemetry).
struct ActivePlan {
  planning::Trajectory trajectory;
  TimePoint since{};        ///< the control thread flies sample(now − since)
  std::uint64_t epoch = 0;  ///< link recovery epoch the plan was made in
};

std::size_t index(ServiceThread t) noexcept {
  return static_cast<std::size_t>(t);
}

double yawOf(const VehicleState& s) noexcept {
  const Eigen::Vector3d x_B = s.q_W_B * Eigen::Vector3d::UnitX();
  return std::atan2(x_B.y(), x_B.x());
}

template <typename T>
void storeMax(std::atomic<T>& a, T v) noexcept {
  if (v > a.load(std::memory_order_relaxed)) a.store(v, std::memory_order_relaxed);
}

}  // namespace

std::string snapshotPath(const ServiceConfig& config) {
  std::string dir = config.state_dir;
  while (dir.size() > 1 && dir.back() == '/') dir.pop_back();
  return dir + "/" + config.snapshot_file;
}

/// The autopilot's pose samples (from the link, on the control thread) for the frames'
/// poses (looked up on the ingest thread): the history under its own small lock.
class PoseFeed final : public PoseSampleSink {
 public:
  PoseFeed(std::size_t samples, double max_gap_s) : history_(samples, max_gap_s) {}
  void onPosition(TimePoint t, const Eigen::Vector3d& p_W_B) noexcept override {
    std::lock_guard<PiMutex> lock(mutex_);
    (void)history_.addPosition(t, p_W_B);  // refusals are counted by the history
  }
  void onAttitude(TimePoint t, const Eigen::Quaterniond& q_W_B) noexcept override {
    std::lock_guard<PiMutex> lock(mutex_);
    (void)history_.addAttitude(t, q_W_B);
  }
  [[nodiscard]] PoseLookup lookup(TimePoint t, Eigen::Isometry3d& T_W_B) noexcept {
    std::lock_guard<PiMutex> lock(mutex_);
    return history_.lookup(t, T_W_B);
  }

 private:
  PiMutex mutex_;
  PoseHistory history_;
};

Eigen::Isometry3d cameraInBody(const FramePoseConfig& c) noexcept {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::Quaterniond(c.camera_q_B_wxyz[0], c.camera_q_B_wxyz[1], c.camera_q_B_wxyz[2],
                                  c.camera_q_B_wxyz[3])
                   .normalized()
                   .toRotationMatrix();
  T.translation() = Eigen::Vector3d(c.camera_p_B_m[0], c.camera_p_B_m[1], c.camera_p_B_m[2]);
  return T;
}

struct OnboardService::Impl {
  Impl(const OnboardConfig& c, const ServiceDeps& d)
      : config(c),
        deps(d),
        clock(*d.clock),
        log(*d.log),
        notifier(*d.notifier),
        sink(*d.telemetry),
        can_transport(d.transport != nullptr ? nullptr : std::make_unique<DroneCanTransport>(c.link, *d.bus)),
        link(c.link, d.transport != nullptr ? *d.transport : *can_transport, *d.clock),
        frames(c.service.frame_queue_depth,
               static_cast<std::size_t>(c.perception.camera.depth_width_px) *
                   static_cast<std::size_t>(c.perception.camera.depth_height_px),
               static_cast<std::size_t>(c.service.rgb_max_width_px) *
                   static_cast<std::size_t>(c.service.rgb_max_height_px)),
        watchdog(*d.notifier, health, d.watchdog_interval),
        snapshot_path(::snbv::snapshotPath(c.service)),
        pose_feed(static_cast<std::size_t>(c.service.frame_pose.history_samples),
                  c.service.frame_pose.max_gap_s),
        T_B_C(cameraInBody(c.service.frame_pose)),
        pose_wait(fromSeconds(c.service.frame_pose.wait_s)) {
    if (c.service.frame_pose.source == FramePoseSource::kAutopilot) link.setPoseSampleSink(&pose_feed);
    const ThreadsConfig& t = c.service.threads;
    const std::array<const ThreadConfig*, kServiceThreadCount> rows{&t.ingest, &t.planning, &t.control,
                                                                    &t.telemetry};
    for (std::size_t i = 0; i < kServiceThreadCount; ++i) {
      thread_config[i] = *rows[i];
      cycles[i] = std::make_unique<CycleStats>(fromSeconds(rows[i]->budget_s));
    }
    stall = fromSeconds(c.service.stall_timeout_s);
    control_period =
        fromSeconds(t.control.period_s > 0.0 ? t.control.period_s : 1.0 / c.link.setpoint_rate_hz);
    telemetry_period = fromSeconds(t.telemetry.period_s > 0.0 ? t.telemetry.period_s : 0.1);
    // The trigger-driven threads wake at least this often to ping and look at their flags.
    idle_wake = std::min(stall / 4, Duration(std::chrono::milliseconds(100)));
    planning_poll = std::min(control_period, Duration(std::chrono::milliseconds(10)));
    mesh_period = fromSeconds(c.service.mesh_period_s);
    mesh_slice = fromSeconds(c.service.mesh_slice_s);
  }

  // ---- start-up helpers -------------------------------------------------------------
  /// Name, CPU and priority of the calling thread from its row. Refusals are logged.
  bool configureThread(ServiceThread which) noexcept {
    const ThreadConfig& t = thread_config[index(which)];
    const char* name = toString(which);
    char thread_name[16];
    std::snprintf(thread_name, sizeof thread_name, "snbv-%s", name);
    (void)pthread_setname_np(pthread_self(), thread_name);
    bool granted = true;
    if (t.cpu >= 0) {
      cpu_set_t set;
      CPU_ZERO(&set);
      CPU_SET(static_cast<std::size_t>(t.cpu), &set);
      if (const int e = pthread_setaffinity_np(pthread_self(), sizeof set, &set); e != 0) {
        log.log(LogLevel::kWarn, kComponent, "%s: CPU %d refused (%s); any CPU", name, t.cpu,
                std::strerror(e));
        granted = false;
      }
    }
    if (t.priority > 0) {
      sched_param p{};
      p.sched_priority = t.priority;
      if (const int e = pthread_setschedparam(pthread_self(), SCHED_FIFO, &p); e != 0) {
        log.log(LogLevel::kWarn, kComponent, "%s: SCHED_FIFO %d refused (%s); SCHED_OTHER", name, t.priority,
                std::strerror(e));
        granted = false;
      }
    } else if (t.nice != 0) {
      if (::setpriority(PRIO_PROCESS, static_cast<id_t>(::gettid()), t.nice) != 0) {
        log.log(LogLevel::kWarn, kComponent, "%s: nice %d refused (%s)", name, t.nice, std::strerror(errno));
        granted = false;
      }
    }
    priority_granted[index(which)].store(granted, std::memory_order_relaxed);
    return granted;
  }

  void observe(ServiceThread t, CycleStage s) noexcept {
    if (deps.observer != nullptr) deps.observer->onCycle(t, s);
  }

  /// Fault injection: sleep (no pings) when a stall was requested for this thread.
  void maybeStall(ServiceThread t) noexcept {
    const std::int64_t ns = stall_ns[index(t)].exchange(0, std::memory_order_relaxed);
    if (ns > 0) std::this_thread::sleep_for(Duration(ns));
  }

  // ---- ingest + mapping -------------------------------------------------------------
  void ingestLoop() noexcept {
    configureThread(ServiceThread::kIngest);
    ThreadHealth& h = *health_of[index(ServiceThread::kIngest)];
    CycleStats& stats = *cycles[index(ServiceThread::kIngest)];
    const Duration max_age = fromSeconds(config.service.max_frame_age_s);
    while (!stop_ingest.load(std::memory_order_acquire)) {
      h.ping(clock.now());
      maybeStall(ServiceThread::kIngest);
      FrameQueue::Slot* slot = frames.pop();
      if (slot == nullptr) {
        (void)frames.wait(idle_wake);
        continue;
      }
      if (clock.now() - slot->depth.stamp > max_age) {  // rule 2: too old to be worth integrating
        dropped_stale.fetch_add(1, std::memory_order_relaxed);
        frames.release(slot);
        continue;
      }
      if (config.service.frame_pose.source == FramePoseSource::kAutopilot && !poseFrame(slot->depth)) {
        frames.release(slot);  // never fused with a guessed pose (counted)
        continue;
      }
      const TimePoint start = clock.now();  // the cycle's work (a wait for the pose stream is not)
      observe(ServiceThread::kIngest, CycleStage::kBegin);
      Status s = pipeline->label(slot->depth, slot->masks);
      observe(ServiceThread::kIngest, CycleStage::kLabelled);
      if (s.isOk()) {
        const TimePoint before_lock = clock.now();
        std::lock_guard<PiMutex> lock(map_mutex);
        storeMax(lock_wait_max_ns, (clock.now() - before_lock).count());
        s = pipeline->integrateLabelled(slot->depth);
        const mapping::MapStats ms = pipeline->map().stats();
        blocks_in_use.store(ms.blocks_in_use, std::memory_order_relaxed);
        blocks_high_water.store(ms.blocks_high_water, std::memory_order_relaxed);
        blocks_evicted.store(ms.blocks_evicted, std::memory_order_relaxed);
        blocks_refused.store(ms.blocks_refused, std::memory_order_relaxed);
      }
      frames.release(slot);
      if (s.isOk() || s.code() == StatusCode::kResourceExhausted) {
        integrated.fetch_add(1, std::memory_order_relaxed);
      } else {
        failed.fetch_add(1, std::memory_order_relaxed);
      }
      stats.record(clock.now() - start);
      observe(ServiceThread::kIngest, CycleStage::kEnd);
    }
    h.ping(clock.now());
  }

  /// T_W_C of `depth` at its stamp from the autopilot's poses. A frame newer than the newest
  /// sample (or arriving before the first one) waits, bounded by wait_s, for the stream to
  /// catch up. False: counted by reason.
  bool poseFrame(DepthImage& depth) noexcept {
    Eigen::Isometry3d T_W_B;
    PoseLookup r = pose_feed.lookup(depth.stamp, T_W_B);
    const TimePoint give_up = clock.now() + pose_wait;
    while ((r == PoseLookup::kAfterHistory || r == PoseLookup::kEmpty) &&
           !stop_ingest.load(std::memory_order_relaxed)) {
      const TimePoint now = clock.now();
      if (now >= give_up || !clock.waitUntil(std::min(give_up, now + Duration(std::chrono::milliseconds(5)))))
        break;
      r = pose_feed.lookup(depth.stamp, T_W_B);
    }
    if (r == PoseLookup::kOk) {
      depth.T_W_C = T_W_B * T_B_C;
      return true;
    }
    (r == PoseLookup::kGap ? pose_gap : pose_outside).fetch_add(1, std::memory_order_relaxed);
    return false;
  }

  // ---- planning ---------------------------------------------------------------------
  void planningLoop() noexcept {
    configureThread(ServiceThread::kPlanning);
    ThreadHealth& h = *health_of[index(ServiceThread::kPlanning)];
    CycleStats& stats = *cycles[index(ServiceThread::kPlanning)];
    const ThreadConfig& row = thread_config[index(ServiceThread::kPlanning)];
    const Duration budget = fromSeconds(row.budget_s);
    const Duration lead = fromSeconds(config.service.replan_lead_s);
    const Duration retry = fromSeconds(config.service.hold_retry_s);
    const Duration period = fromSeconds(row.period_s);
    VehicleState state{};
    bool has_state = false;
    bool has_plan = false;
    TimePoint plan_end{};
    TimePoint last_plan{};
    TimePoint retry_at{};
    std::uint64_t planned_epoch = 0;
    TimePoint next = clock.now();
    while (!stop_planning.load(std::memory_order_acquire)) {
      next += planning_poll;
      if (!clock.waitUntil(next)) break;
      const TimePoint now = clock.now();
      if (now - next > planning_poll) next = now;
      h.ping(now);
      maybeStall(ServiceThread::kPlanning);
      if (state_to_planning.take()) {
        state = state_to_planning.front();
        has_state = true;
      }
      if (!has_state || done.load(std::memory_order_relaxed) ||
          hold_requested.load(std::memory_order_relaxed)) {
        continue;
      }
      const LinkState ls = link_state.load(std::memory_order_relaxed);
      // Paused while out of contact or while the autopilot is not armed in GUIDED (the
      // pilot flies): back in GUIDED the link holds and the plan starts from that pose.
      if (ls == LinkState::kDown || ls == LinkState::kStandby) continue;
      const std::uint64_t epoch = recovery_epoch.load(std::memory_order_acquire);
      const bool recovering = ls == LinkState::kHolding && epoch != planned_epoch;
      const bool trajectory_ending = !has_plan || now + lead >= plan_end;
      const bool period_due = period > Duration::zero() && now - last_plan >= period;
      if (!recovering && !((trajectory_ending || period_due) && now >= retry_at)) continue;

      observe(ServiceThread::kPlanning, CycleStage::kBegin);
      const TimePoint start = clock.now();
      const Deadline deadline(clock, start + budget);
      {
        // The only map access of planning: the snapshot, under the map lock.
        std::lock_guard<PiMutex> lock(map_mutex);
        pipeline->snapshot();
      }
      snapshot_max_ns_store(clock.now() - start);
      const planning::PlanResult* r = &pipeline->planOnSnapshot(state, deadline);
      const TimePoint end = clock.now();
      const Duration took = end - start;
      stats.record(took);
      plans.fetch_add(1, std::memory_order_relaxed);
      last_plan = end;
      mode.store(static_cast<std::uint8_t>(r->mode), std::memory_order_relaxed);
      target_index.store(r->target_index, std::memory_order_relaxed);
      if (r->mode == planning::Mode::kDone) done.store(true, std::memory_order_relaxed);
      if (r->overrun || took > budget) {
        // Keep the previous safe trajectory: the control thread flies it to its end, then holds.
        plans_overrun.fetch_add(1, std::memory_order_relaxed);
        retry_at = end;
      } else if (!r->trajectory.empty() && r->trajectory.duration_s() > 0.0) {
        ActivePlan& back = plan_to_control.back();
        back.trajectory = r->trajectory;
        back.since = end;
        back.epoch = epoch;
        plan_to_control.publish();
        plan_to_telemetry.publish(back);
        plans_published.fetch_add(1, std::memory_order_relaxed);
        has_plan = true;
        plan_end = end + fromSeconds(r->trajectory.duration_s());
        planned_epoch = epoch;
      } else {
        plans_hold.fetch_add(1, std::memory_order_relaxed);
        // The planner holds once after the target changes (its snapshot was of the old
        // target): plan again at once with a fresh snapshot; otherwise wait a little.
        retry_at = r->event == planning::StrategyEvent::kTargetAcquired ? end : end + retry;
        has_plan = false;
        // A hold is an answer too: after a link recovery it lets the link accept goals.
        if (recovering) {
          ActivePlan& back = plan_to_control.back();
          back.trajectory = planning::Trajectory{};
          back.since = end;
          back.epoch = epoch;
          plan_to_control.publish();
          planned_epoch = epoch;
        }
      }
      observe(ServiceThread::kPlanning, CycleStage::kEnd);
    }
    h.ping(clock.now());
  }

  // ---- control ----------------------------------------------------------------------
  void controlLoop() noexcept {
    configureThread(ServiceThread::kControl);
    keepFatalSignalsOffThisThread();  // a SIGQUIT/SIGABRT is handled elsewhere while this thread holds
    ThreadHealth& h = *health_of[index(ServiceThread::kControl)];
    CycleStats& stats = *cycles[index(ServiceThread::kControl)];
    const ActivePlan* active = nullptr;
    bool has_state = false;
    VehicleState state{};
    Setpoint hold{};
    bool has_hold = false;
    std::uint64_t epoch = 0;
    LinkState previous = LinkState::kDown;
    bool failure_hold = false;
    std::uint8_t last_mode = mode.load(std::memory_order_relaxed);
    std::size_t last_target = target_index.load(std::memory_order_relaxed);
    TimePoint next = clock.now();
    while (!stop_all.load(std::memory_order_acquire)) {
      next += control_period;
      if (!clock.waitUntil(next)) break;
      const TimePoint now = clock.now();
      if (now - next > control_period) {
        control_missed.fetch_add(static_cast<std::uint64_t>((now - next) / control_period),
                                 std::memory_order_relaxed);
        next = now;
      }
      h.ping(now);
      maybeStall(ServiceThread::kControl);
      observe(ServiceThread::kControl, CycleStage::kBegin);
      const TimePoint start = clock.now();

      link.spinOnce();
      const LinkState ls = link.state();
      if (ls == LinkState::kHolding && previous != LinkState::kHolding) {
        epoch = recovery_epoch.fetch_add(1, std::memory_order_acq_rel) + 1;
        active = nullptr;  // the link holds; the old trajectory no longer starts from here
      }
      previous = ls;
      link_state.store(ls, std::memory_order_relaxed);
      if (link.vehicleState(state)) {
        has_state = true;
        state_to_planning.publish(state);
        state_to_telemetry.publish(state);
      }
      if (ls == LinkState::kStandby) {
        active = nullptr;  // the pilot flies: the trajectory stops here, never resumes
        has_hold = false;
      }
      if (plan_to_control.take()) {
        const ActivePlan& p = plan_to_control.front();
        if (p.epoch != epoch) {
          stale_plans.fetch_add(1, std::memory_order_relaxed);  // made before the last hold
        } else {
          if (ls == LinkState::kHolding) link.resumeAfterRecovery();
          active = p.trajectory.empty() ? nullptr : &p;
          if (active == nullptr) has_hold = false;
        }
      }
      // An onboard fault (a thread stuck): the first thing sent is a hold where the vehicle
      // is, and no trajectory is flown until every thread is alive again.
      const bool faulty = !health.allAlive(now);
      if (faulty && !failure_hold) {
        failure_hold = true;
        active = nullptr;
        has_hold = false;
        (void)link.holdNow();
        link.setServiceHealth(dronecan::NodeStatus::kError);
        link.statusText(mavlink::kSevCritical, "snbv: onboard fault, holding");
      } else if (!faulty && failure_hold) {
        failure_hold = false;
        link.setServiceHealth(dronecan::NodeStatus::kOk);
      }
      if (failure_hold) active = nullptr;
      announce(last_mode, last_target);

      const bool fatal = fatalSignalPending() != 0;  // dying of SIGQUIT/SIGABRT: hold first
      const bool stopping = hold_requested.load(std::memory_order_acquire) || fatal;
      if (stopping && active != nullptr) {
        active = nullptr;
        has_hold = false;
      }
      if (active != nullptr) {
        const double t_s = toSeconds(now - active->since);
        if (t_s >= active->trajectory.duration_s()) {
          // Flown to its end: hold at its last viewpoint (where the planner will plan from).
          hold = active->trajectory.sample(active->trajectory.duration_s(), now);
          hold.v_W.setZero();
          hold.a_W.setZero();
          hold.yaw_rate_radps = 0.0;
          has_hold = true;
          active = nullptr;
        } else {
          send(active->trajectory.sample(t_s, now), false);
        }
      }
      if (active == nullptr && has_state) {
        if (!has_hold) {  // hold where the vehicle is
          hold = Setpoint{};
          hold.p_W = state.p_W_B;
          hold.yaw_rad = yawOf(state);
          has_hold = true;
        }
        hold.stamp = now;
        send(hold, true);
        if (stopping) hold_sent.store(true, std::memory_order_release);
        if (fatal) acknowledgeFatalHold();
      }
      holding.store(active == nullptr, std::memory_order_relaxed);

      const LinkStats& l = link.stats();
      link_control_losses.store(l.control_losses, std::memory_order_relaxed);
      autopilot_reboots.store(l.autopilot_reboots, std::memory_order_relaxed);
      stream_requests.store(l.stream_requests_sent, std::memory_order_relaxed);
      streams_stopped.store(l.streams_stopped, std::memory_order_relaxed);
      failure_holds.store(l.failure_holds, std::memory_order_relaxed);
      link_losses.store(l.link_losses, std::memory_order_relaxed);
      link_recoveries.store(l.recoveries, std::memory_order_relaxed);
      link_state_updates.store(l.state_updates, std::memory_order_relaxed);
      const TimeSyncStats ts = link.timeSync().stats(now);
      clock_offset_ns.store(std::llround(ts.offset_s * 1e9), std::memory_order_relaxed);
      clock_drift_ppb.store(std::llround(ts.drift_ppm * 1e3), std::memory_order_relaxed);
      timesync_samples.store(ts.samples, std::memory_order_relaxed);
      timesync_rejected.store(ts.rejected_rtt + ts.rejected_unmatched, std::memory_order_relaxed);
      timesync_resets.store(ts.resets, std::memory_order_relaxed);
      const TransportStats b = link.transport().stats();
      bus_tx_dropped.store(b.tx_dropped, std::memory_order_relaxed);
      bus_tx_hw.store(b.tx_high_water, std::memory_order_relaxed);
      bus_rx_hw.store(b.rx_high_water, std::memory_order_relaxed);
      bus_reconnects.store(b.reconnects, std::memory_order_relaxed);
      stats.record(clock.now() - start);
      observe(ServiceThread::kControl, CycleStage::kEnd);
    }
    h.ping(clock.now());
  }

  void snapshot_max_ns_store(Duration d) noexcept { storeMax(snapshot_max_ns, d.count()); }

  /// STATUSTEXT for the ground station when the mission's mode or target changes (the
  /// link rate-limits them). Control thread only; no allocation.
  void announce(std::uint8_t& last_mode, std::size_t& last_target) noexcept {
    const std::uint8_t m = mode.load(std::memory_order_relaxed);
    const std::size_t k = target_index.load(std::memory_order_relaxed);
    if (m == last_mode && k == last_target) return;
    char text[51];
    const auto pm = static_cast<planning::Mode>(m);
    if (pm == planning::Mode::kDone) {
      std::snprintf(text, sizeof text, "snbv: acquisition done, %zu targets", targets.size());
    } else if (k != last_target) {
      std::snprintf(text, sizeof text, "snbv: target %zu acquired", last_target + 1);
    } else {
      std::snprintf(text, sizeof text, "snbv: %s, target %zu", toString(pm), k + 1);
    }
    link.statusText(mavlink::kSevInfo, text);
    last_mode = m;
    last_target = k;
  }

  void send(const Setpoint& sp, bool is_hold) noexcept {
    if (link.setSetpoint(sp).isOk()) {
      (is_hold ? hold_setpoints : setpoints_sent).fetch_add(1, std::memory_order_relaxed);
    } else {
      setpoints_refused.fetch_add(1, std::memory_order_relaxed);
    }
  }

  // ---- telemetry --------------------------------------------------------------------
  void telemetryLoop() noexcept {
    configureThread(ServiceThread::kTelemetry);
    ThreadHealth& h = *health_of[index(ServiceThread::kTelemetry)];
    CycleStats& stats = *cycles[index(ServiceThread::kTelemetry)];
    TimePoint next = clock.now();
    TimePoint next_mesh = next + mesh_period;
    bool meshing = false;  // a mesh is under way: copying the map (copying) or building it
    bool copying = false;
    char status_text[160] = {};
    char last_text[160] = {};
    while (!stop_all.load(std::memory_order_acquire)) {
      next += telemetry_period;
      if (!clock.waitUntil(next)) break;
      const TimePoint now = clock.now();
      if (now - next > telemetry_period) next = now;
      h.ping(now);
      maybeStall(ServiceThread::kTelemetry);
      observe(ServiceThread::kTelemetry, CycleStage::kBegin);
      const TimePoint start = clock.now();

      if (state_to_telemetry.take()) sink.pose(state_to_telemetry.front());
      if (plan_to_telemetry.take())
        sink.path(plan_to_telemetry.front().trajectory, plan_to_telemetry.front().since);
      if (!ready.load(std::memory_order_relaxed)) {
        // READY=1: the service is up (maps since create(), every thread running). The
        // autopilot may boot later (bench, slow boot): its state goes in STATUS= and the
        // counters, and the watchdog is fed all the same.
        notifier.ready();
        ready.store(true, std::memory_order_relaxed);
        log.log(LogLevel::kInfo, kComponent, "ready: service up, maps of %zu blocks, autopilot link %s",
                blocks_capacity, toString(link_state.load(std::memory_order_relaxed)));
      }
      const MissionStatus ms = status();
      sink.status(ms);
      formatStatus(ms, status_text, sizeof status_text);
      if (std::strcmp(status_text, last_text) != 0) {
        notifier.status(status_text);
        std::memcpy(last_text, status_text, sizeof last_text);
      }
      watchdog.tick(now);
      watchdog_sent.store(watchdog.sent(), std::memory_order_relaxed);
      watchdog_withheld.store(watchdog.withheld(), std::memory_order_relaxed);
      sink.counters(counters());
      if (mirror != nullptr) {
        if (!meshing && now >= next_mesh) meshing = copying = true;
        if (meshing) {
          meshStep(start + mesh_slice, copying, meshing);
          if (!meshing) next_mesh = now + mesh_period;
        }
      }
      log.drain(256);
      stats.record(clock.now() - start);
      observe(ServiceThread::kTelemetry, CycleStage::kEnd);
    }
    h.ping(clock.now());
  }

  /// The map mesh, a slice per telemetry cycle until `slice_end`: first the copy of the
  /// changed blocks into the mirror, kMeshCopyBlocks per map lock hold (try_lock: a busy
  /// map is retried next cycle, counted), then the marching cubes on the mirror without
  /// the lock, kMeshBuildBlocks per step, then the sink. Telemetry thread only.
  void meshStep(TimePoint slice_end, bool& copying, bool& meshing) noexcept {
    constexpr int kMeshCopyBlocks = 64;  // ~0.5 MB copied per hold (n = 8)
    constexpr int kMeshBuildBlocks = 8;
    do {
      if (copying) {
        std::unique_lock<PiMutex> lock(map_mutex, std::try_to_lock);
        if (!lock.owns_lock()) {
          meshes_skipped.fetch_add(1, std::memory_order_relaxed);
          return;
        }
        const TimePoint locked = clock.now();
        const bool complete = mirror->sync(pipeline->map(), kMeshCopyBlocks);
        lock.unlock();
        storeMax(mesh_lock_hold_max_ns, (clock.now() - locked).count());
        copying = !complete;
      } else {
        bool built = false;
        try {
          built = mirror->build(kMeshBuildBlocks);
        } catch (const std::bad_alloc&) {  // the mesh vectors could not grow: drop this mesh
          meshes_failed.fetch_add(1, std::memory_order_relaxed);
          meshing = false;
          return;
        }
        if (built) {
          sink.mesh(mirror->mesh());
          meshes.fetch_add(1, std::memory_order_relaxed);
          mesh_blocks_truncated.store(mirror->blocksTruncated(), std::memory_order_relaxed);
          meshing = false;
          return;
        }
      }
    } while (clock.now() < slice_end);
  }

  [[nodiscard]] MissionStatus status() const noexcept {
    MissionStatus s;
    s.mode = static_cast<planning::Mode>(mode.load(std::memory_order_relaxed));
    s.target_count = targets.size();
    s.target_index = target_index.load(std::memory_order_relaxed);
    if (s.mode == planning::Mode::kDone) s.target_index = s.target_count;
    const std::size_t k = std::min(s.target_index, targets.size() - 1);
    s.target_class = targets[k];
    s.holding = holding.load(std::memory_order_relaxed);
    s.stopping = hold_requested.load(std::memory_order_relaxed);
    s.link = link_state.load(std::memory_order_relaxed);
    s.ready = ready.load(std::memory_order_relaxed);
    return s;
  }

  [[nodiscard]] ServiceCounters counters() const noexcept {
    ServiceCounters c;
    const TimePoint now = clock.now();
    for (std::size_t i = 0; i < kServiceThreadCount; ++i) {
      c.cycles[i] = cycles[i]->snapshot();
      c.alive[i] = health_of[i] != nullptr && health_of[i]->alive(now);
      c.priority_granted[i] = priority_granted[i].load(std::memory_order_relaxed);
    }
    const FrameQueueStats q = frames.stats();
    c.frames_in = q.pushed;
    c.frames_dropped_full = q.dropped_full;
    c.frames_dropped_stale = dropped_stale.load(std::memory_order_relaxed);
    c.frames_rejected = q.rejected_invalid + failed.load(std::memory_order_relaxed);
    c.frames_integrated = integrated.load(std::memory_order_relaxed);
    c.frame_queue_high_water = q.high_water;
    c.frame_queue_capacity = q.capacity;
    c.map_lock_wait_max_s = toSeconds(Duration(lock_wait_max_ns.load(std::memory_order_relaxed)));
    c.plan_snapshot_max_s = toSeconds(Duration(snapshot_max_ns.load(std::memory_order_relaxed)));
    c.map_blocks_in_use = blocks_in_use.load(std::memory_order_relaxed);
    c.map_blocks_capacity = blocks_capacity;
    c.map_blocks_high_water = blocks_high_water.load(std::memory_order_relaxed);
    c.map_blocks_evicted = blocks_evicted.load(std::memory_order_relaxed);
    c.map_blocks_refused = blocks_refused.load(std::memory_order_relaxed);
    c.plans = plans.load(std::memory_order_relaxed);
    c.plans_published = plans_published.load(std::memory_order_relaxed);
    c.plans_hold = plans_hold.load(std::memory_order_relaxed);
    c.plans_overrun = plans_overrun.load(std::memory_order_relaxed);
    c.setpoints_sent = setpoints_sent.load(std::memory_order_relaxed);
    c.hold_setpoints = hold_setpoints.load(std::memory_order_relaxed);
    c.setpoints_refused = setpoints_refused.load(std::memory_order_relaxed);
    c.control_missed_periods = control_missed.load(std::memory_order_relaxed);
    c.link_state = link_state.load(std::memory_order_relaxed);
    c.link_losses = link_losses.load(std::memory_order_relaxed);
    c.link_recoveries = link_recoveries.load(std::memory_order_relaxed);
    c.link_control_losses = link_control_losses.load(std::memory_order_relaxed);
    c.autopilot_reboots = autopilot_reboots.load(std::memory_order_relaxed);
    c.stream_requests = stream_requests.load(std::memory_order_relaxed);
    c.streams_stopped = streams_stopped.load(std::memory_order_relaxed);
    c.failure_holds = failure_holds.load(std::memory_order_relaxed);
    c.stale_plans = stale_plans.load(std::memory_order_relaxed);
    c.link_state_updates = link_state_updates.load(std::memory_order_relaxed);
    c.frames_pose_outside = pose_outside.load(std::memory_order_relaxed);
    c.frames_pose_gap = pose_gap.load(std::memory_order_relaxed);
    c.frames_dropped_no_pose = c.frames_pose_outside + c.frames_pose_gap;
    c.clock_offset_s = static_cast<double>(clock_offset_ns.load(std::memory_order_relaxed)) * 1e-9;
    c.clock_drift_ppm = static_cast<double>(clock_drift_ppb.load(std::memory_order_relaxed)) * 1e-3;
    c.timesync_samples = timesync_samples.load(std::memory_order_relaxed);
    c.timesync_rejected = timesync_rejected.load(std::memory_order_relaxed);
    c.timesync_resets = timesync_resets.load(std::memory_order_relaxed);
    c.bus_tx_dropped = bus_tx_dropped.load(std::memory_order_relaxed);
    c.bus_tx_high_water = bus_tx_hw.load(std::memory_order_relaxed);
    c.bus_rx_high_water = bus_rx_hw.load(std::memory_order_relaxed);
    c.bus_reconnects = bus_reconnects.load(std::memory_order_relaxed);
    c.meshes = meshes.load(std::memory_order_relaxed);
    c.meshes_skipped = meshes_skipped.load(std::memory_order_relaxed);
    c.meshes_failed = meshes_failed.load(std::memory_order_relaxed);
    c.mesh_blocks_truncated = mesh_blocks_truncated.load(std::memory_order_relaxed);
    c.mesh_lock_hold_max_s = toSeconds(Duration(mesh_lock_hold_max_ns.load(std::memory_order_relaxed)));
    c.watchdog_sent = watchdog_sent.load(std::memory_order_relaxed);
    c.watchdog_withheld = watchdog_withheld.load(std::memory_order_relaxed);
    c.log_dropped = log.stats().dropped;
    return c;
  }

  void joinAll() noexcept {
    stop_planning.store(true, std::memory_order_release);
    stop_ingest.store(true, std::memory_order_release);
    stop_all.store(true, std::memory_order_release);
    clock.cancelWaits();
    frames.wake();
    for (auto& t : threads) {
      if (t.joinable()) t.join();
    }
    clock.resetCancel();
  }

  OnboardConfig config;
  ServiceDeps deps;
  Clock& clock;
  Logger& log;
  Notifier& notifier;
  TelemetrySink& sink;
  std::vector<ClassId> targets;
  std::unique_ptr<OnboardPipeline> pipeline;
  std::unique_ptr<MeshMirror> mirror;                // telemetry thread only; null when mesh_period_s is 0
  std::unique_ptr<DroneCanTransport> can_transport;  // when deps give a CAN bus, not a transport
  AutopilotLink link;                                // control thread only
  FrameQueue frames;
  HealthMonitor health;
  WatchdogFeeder watchdog;  // telemetry thread only
  std::array<ThreadHealth*, kServiceThreadCount> health_of{};
  std::array<ThreadConfig, kServiceThreadCount> thread_config{};
  std::array<std::unique_ptr<CycleStats>, kServiceThreadCount> cycles;
  std::array<std::atomic<bool>, kServiceThreadCount> priority_granted{};
  std::array<std::atomic<std::int64_t>, kServiceThreadCount> stall_ns{};
  std::array<std::thread, kServiceThreadCount> threads;
  std::string snapshot_path;
  std::size_t loaded_blocks = 0;
  bool snapshot_blocked = false;  // a refused snapshot that could not be moved aside is in the way
  std::size_t blocks_capacity = 0;
  Duration stall{};
  Duration control_period{};
  Duration telemetry_period{};
  Duration idle_wake{};
  Duration planning_poll{};
  Duration mesh_period{};
  Duration mesh_slice{};

  PiMutex map_mutex;  // integrate() vs the planner's snapshot and the mesh copy (priority inheritance)
  Latest<VehicleState> state_to_planning;
  Latest<VehicleState> state_to_telemetry;
  Latest<ActivePlan> plan_to_control;
  Latest<ActivePlan> plan_to_telemetry;

  bool started = false;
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
  std::atomic<LinkState> link_state{LinkState::kDown};
  std::atomic<std::uint64_t> recovery_epoch{0};

  std::atomic<std::uint64_t> dropped_stale{0}, integrated{0}, failed{0};
  std::atomic<std::int64_t> lock_wait_max_ns{0};
  std::atomic<std::int64_t> snapshot_max_ns{0};
  std::atomic<std::size_t> blocks_in_use{0}, blocks_high_water{0};
  std::atomic<std::uint64_t> blocks_evicted{0}, blocks_refused{0};
  std::atomic<std::uint64_t> plans{0}, plans_published{0}, plans_hold{0}, plans_overrun{0};
  std::atomic<std::uint64_t> setpoints_sent{0}, hold_setpoints{0}, setpoints_refused{0}, control_missed{0};
  std::atomic<std::uint64_t> link_losses{0}, link_recoveries{0}, link_state_updates{0}, bus_tx_dropped{0},
      bus_reconnects{0};
  std::atomic<std::uint64_t> link_control_losses{0}, autopilot_reboots{0}, stream_requests{0},
      streams_stopped{0};
  std::atomic<std::uint64_t> failure_holds{0}, stale_plans{0};
  PoseFeed pose_feed;
  Eigen::Isometry3d T_B_C;
  Duration pose_wait;
  std::atomic<std::uint64_t> pose_outside{0}, pose_gap{0};
  std::atomic<std::int64_t> clock_offset_ns{0}, clock_drift_ppb{0};
  std::atomic<std::uint64_t> timesync_samples{0}, timesync_rejected{0}, timesync_resets{0};
  std::atomic<std::size_t> bus_tx_hw{0}, bus_rx_hw{0};
  std::atomic<std::uint64_t> meshes{0}, meshes_skipped{0}, meshes_failed{0}, mesh_blocks_truncated{0};
  std::atomic<std::int64_t> mesh_lock_hold_max_ns{0};
  std::atomic<std::uint64_t> watchdog_sent{0}, watchdog_withheld{0};
};

OnboardService::OnboardService(std::unique_ptr<Impl> impl) noexcept : impl_(std::move(impl)) {}
OnboardService::~OnboardService() {
  stop();
}

Result<std::unique_ptr<OnboardService>> OnboardService::create(const OnboardConfig& config,
                                                               const ServiceDeps& deps) {
  if (deps.clock == nullptr || (deps.bus == nullptr && deps.transport == nullptr) ||
      deps.notifier == nullptr || deps.telemetry == nullptr || deps.log == nullptr) {
    return Err{Status{StatusCode::kInvalidArgument, "service: a dependency is missing"}};
  }
  std::vector<ClassId> targets;
  for (const auto& name : config.service.targets) {
    const auto id = classId(name);
    if (!id) return Err{Status{StatusCode::kInvalidArgument, "service: unknown target class"}};
    targets.push_back(*id);
  }
  if (targets.empty()) return Err{Status{StatusCode::kInvalidArgument, "service: no target"}};
  auto impl = std::make_unique<Impl>(config, deps);
  impl->targets = targets;
  auto pipeline = OnboardPipeline::create(config, targets, *deps.clock);
  if (!pipeline) return Err{pipeline.error()};
  impl->pipeline = std::move(pipeline).value();
  impl->blocks_capacity = impl->pipeline->map().stats().blocks_capacity;
  if (config.service.mesh_period_s > 0.0) {
    auto mirror = MeshMirror::create(config.mapping, config.service.mesh_max_blocks);
    if (!mirror) return Err{mirror.error()};
    impl->mirror = std::move(mirror).value();
  }

  if (config.service.load_snapshot && ::access(impl->snapshot_path.c_str(), R_OK) == 0) {
    const Status loaded = impl->pipeline->loadMap(impl->snapshot_path.c_str());
    if (loaded.isOk()) {
      impl->loaded_blocks = impl->pipeline->map().stats().blocks_in_use;
      impl->blocks_in_use.store(impl->loaded_blocks);
      deps.log->log(LogLevel::kInfo, kComponent, "map snapshot %s loaded: %zu blocks",
                    impl->snapshot_path.c_str(), impl->loaded_blocks);
    } else {
      // Kept, never overwritten by the next save: moved aside under a name of its own.
      const std::string aside = moveAside(impl->snapshot_path);
      deps.log->log(LogLevel::kWarn, kComponent, "map snapshot %s refused (%.*s); %s%s",
                    impl->snapshot_path.c_str(), static_cast<int>(loaded.message().size()),
                    loaded.message().data(), aside.empty() ? "could not be moved aside: " : "moved aside to ",
                    aside.empty() ? std::strerror(errno) : aside.c_str());
      impl->snapshot_blocked = aside.empty();  // then no save may replace it
    }
  }
  const TimePoint now = deps.clock->now();
  for (std::size_t i = 0; i < kServiceThreadCount; ++i) {
    impl->health_of[i] = impl->health.add(toString(static_cast<ServiceThread>(i)), impl->stall, now);
  }
  return std::unique_ptr<OnboardService>(new OnboardService(std::move(impl)));
}

Status OnboardService::start() {
  Impl& m = *impl_;
  if (m.started) return {StatusCode::kInvalidArgument, "service already started"};
  m.started = true;
  // Labelling stays on the ingest thread: OpenCV's own worker pool would compete with the
  // service's threads for the two cores and spread its allocations over threads of its own.
  (void)setOpenCvThreads(1);
  const TimePoint now = m.clock.now();
  for (ThreadHealth* h : m.health_of) h->ping(now);
  try {
    m.threads[index(ServiceThread::kIngest)] = std::thread([&m] { m.ingestLoop(); });
    m.threads[index(ServiceThread::kPlanning)] = std::thread([&m] { m.planningLoop(); });
    m.threads[index(ServiceThread::kControl)] = std::thread([&m] { m.controlLoop(); });
    m.threads[index(ServiceThread::kTelemetry)] = std::thread([&m] { m.telemetryLoop(); });
  } catch (const std::exception&) {
    m.joinAll();
    return {StatusCode::kInternal, "cannot create the service threads"};
  }
  const ThreadsConfig& t = m.config.service.threads;
  m.log.log(LogLevel::kInfo, kComponent,
            "started: ingest %.0f ms budget, planning %.0f ms, control %.1f ms every %.1f ms, telemetry "
            "every %.0f ms",
            t.ingest.budget_s * 1e3, t.planning.budget_s * 1e3, t.control.budget_s * 1e3,
            toSeconds(m.control_period) * 1e3, toSeconds(m.telemetry_period) * 1e3);
  return Status::ok();
}

bool OnboardService::pushFrame(const DepthImage& depth, const InstanceMasks& masks) noexcept {
  return impl_->frames.push(depth, masks);
}

Status OnboardService::shutdown() noexcept {
  Impl& m = *impl_;
  if (!m.started) return Status::ok();
  // 1. Hold: the control thread streams a hold at the current pose from its next cycle.
  m.hold_requested.store(true, std::memory_order_release);
  for (int i = 0; i < 10 && !m.hold_sent.load(std::memory_order_acquire); ++i) {
    if (!m.clock.waitUntil(m.clock.now() + m.control_period)) break;
  }
  // 2. Stop planning, then ingest: the map stops changing.
  m.stop_planning.store(true, std::memory_order_release);
  if (m.threads[index(ServiceThread::kPlanning)].joinable())
    m.threads[index(ServiceThread::kPlanning)].join();
  m.stop_ingest.store(true, std::memory_order_release);
  m.frames.wake();
  if (m.threads[index(ServiceThread::kIngest)].joinable()) m.threads[index(ServiceThread::kIngest)].join();
  // 3. Snapshot (temp file + fsync + rename + directory fsync), under the map lock so that
  //    no mesh is being extracted meanwhile.
  Status saved = Status::ok();
  if (m.config.service.save_snapshot && m.snapshot_blocked) {
    saved = Status(StatusCode::kIoError,
                   "the refused snapshot at its path could not be moved aside: not replaced");
    m.log.log(LogLevel::kError, kComponent, "map snapshot %s not saved: %.*s", m.snapshot_path.c_str(),
              static_cast<int>(saved.message().size()), saved.message().data());
  } else if (m.config.service.save_snapshot) {
    std::lock_guard<PiMutex> lock(m.map_mutex);
    ::mkdir(m.config.service.state_dir.c_str(), 0700);  // made at start (StateDir); kept for embedders
    saved = m.pipeline->saveMap(m.snapshot_path.c_str());
    if (saved.isOk()) {
      m.log.log(LogLevel::kInfo, kComponent, "map snapshot saved: %s (%zu blocks)", m.snapshot_path.c_str(),
                m.pipeline->map().stats().blocks_in_use);
    } else {
      m.log.log(LogLevel::kError, kComponent, "map snapshot %s not saved: %.*s", m.snapshot_path.c_str(),
                static_cast<int>(saved.message().size()), saved.message().data());
    }
  }
  // What the link went through, once (the same counters are in the telemetry).
  m.log.log(LogLevel::kInfo, kComponent,
            "autopilot link: lost %llu times, recovered %llu, bus re-joined %llu times",
            static_cast<unsigned long long>(m.link_losses.load(std::memory_order_relaxed)),
            static_cast<unsigned long long>(m.link_recoveries.load(std::memory_order_relaxed)),
            static_cast<unsigned long long>(m.bus_reconnects.load(std::memory_order_relaxed)));
  // 4. Tell the service manager, then stop streaming.
  m.notifier.stopping();
  m.joinAll();
  m.log.drain();
  return saved;
}

void OnboardService::stop() noexcept {
  if (impl_ && impl_->started) impl_->joinAll();
}

ServiceCounters OnboardService::counters() const noexcept {
  return impl_->counters();
}
MissionStatus OnboardService::status() const noexcept {
  return impl_->status();
}
bool OnboardService::missionDone() const noexcept {
  return impl_->done.load(std::memory_order_relaxed);
}
const std::string& OnboardService::snapshotPath() const noexcept {
  return impl_->snapshot_path;
}
std::size_t OnboardService::loadedBlocks() const noexcept {
  return impl_->loaded_blocks;
}

void OnboardService::injectStall(ServiceThread thread, Duration duration) noexcept {
  impl_->stall_ns[index(thread)].store(duration.count(), std::memory_order_relaxed);
}

}  // namespace snbv
