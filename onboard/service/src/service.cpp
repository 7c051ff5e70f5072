// The service topology: every thread, queue and connection of snbv_onboard (service.hpp).
// The four loops are in their own files, each with its own state (ingest_loop.cpp,
// planning_loop.cpp, control_loop.cpp, telemetry_loop.cpp); what they share is
// ServiceState (service_state.hpp). Here: building them, starting, stopping, the snapshot.
#include "snbv/service/service.hpp"

#include <pthread.h>
#include <sched.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <mutex>
#include <thread>
#include <vector>

#include "control_loop.hpp"
#include "ingest_loop.hpp"
#include "planning_loop.hpp"
#include "service_state.hpp"
#include "snbv/msgs/coco.hpp"
#include "snbv/perception/depth_segmenter.hpp"
#include "snbv/service/state_dir.hpp"
#include "telemetry_loop.hpp"

namespace snbv {

using service_detail::index;
using service_detail::kComponent;

std::string snapshotPath(const ServiceConfig& config) {
  std::string dir = config.state_dir;
  while (dir.size() > 1 && dir.back() == '/') dir.pop_back();
  return dir + "/" + config.snapshot_file;
}

namespace service_detail {

ServiceState::ServiceState(const OnboardServiceConfig& c, const ServiceDeps& d)
    : config(c),
      deps(d),
      clock(*d.clock),
      log(*d.log),
      frames(c.service.frame_queue_depth,
             static_cast<std::size_t>(c.perception.camera.depth_width_px) *
                 static_cast<std::size_t>(c.perception.camera.depth_height_px),
             static_cast<std::size_t>(c.service.rgb_max_width_px) *
                 static_cast<std::size_t>(c.service.rgb_max_height_px)) {
  const ThreadsConfig& t = c.service.threads;
  const std::array<const ThreadConfig*, kServiceThreadCount> rows{&t.ingest, &t.planning, &t.control,
                                                                  &t.telemetry};
  for (std::size_t i = 0; i < kServiceThreadCount; ++i) {
    thread_config[i] = *rows[i];
    cycles[i] = std::make_unique<CycleStats>(fromSeconds(rows[i]->budget_s));
  }
  stall = fromSeconds(c.service.stall_timeout_s);
  control_period = fromSeconds(t.control.period_s > 0.0 ? t.control.period_s : 1.0 / c.link.setpoint_rate_hz);
  telemetry_period = fromSeconds(t.telemetry.period_s > 0.0 ? t.telemetry.period_s : 0.1);
  // The trigger-driven threads wake at least this often to ping and look at their flags.
  idle_wake = std::min(stall / 4, Duration(std::chrono::milliseconds(100)));
}

bool ServiceState::configureThread(ServiceThread which) noexcept {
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
      log.log(LogLevel::kWarn, kComponent, "%s: CPU %d refused (%s); any CPU", name, t.cpu, std::strerror(e));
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

void ServiceState::maybeStall(ServiceThread t) noexcept {
  const std::int64_t ns = stall_ns[index(t)].exchange(0, std::memory_order_relaxed);
  if (ns > 0) std::this_thread::sleep_for(Duration(ns));
}

bool ServiceState::nextCycle(ServiceThread t, TimePoint& next, Duration period, TimePoint& now,
                             std::atomic<std::uint64_t>* missed) noexcept {
  next += period;
  if (!clock.waitUntil(next)) return false;
  now = clock.now();
  if (now - next > period) {
    if (missed != nullptr)
      missed->fetch_add(static_cast<std::uint64_t>((now - next) / period), std::memory_order_relaxed);
    next = now;
  }
  healthOf(t).ping(now);
  maybeStall(t);
  return true;
}

MissionStatus ServiceState::status() const noexcept {
  MissionStatus s;
  s.mode = static_cast<planning::Mode>(mode.load(std::memory_order_relaxed));
  s.target_count = targets.size();
  s.target_index = target_index.load(std::memory_order_relaxed);
  if (s.mode == planning::Mode::kDone) s.target_index = s.target_count;
  const std::size_t k = std::min(s.target_index, targets.size() - 1);
  s.target_class = targets[k];
  s.holding = holding.load(std::memory_order_relaxed);
  s.stopping = hold_requested.load(std::memory_order_relaxed);
  s.link = cells.link_state.load(std::memory_order_relaxed);
  s.ready = ready.load(std::memory_order_relaxed);
  return s;
}

ServiceCounters ServiceState::counters() const noexcept {
  ServiceCounters c;
  const TimePoint now = clock.now();
  for (std::size_t i = 0; i < kServiceThreadCount; ++i) {
    c.cycles[i] = cycles[i]->snapshot();
    c.alive[i] = health_of[i] != nullptr && health_of[i]->alive(now);
    c.priority_granted[i] = priority_granted[i].load(std::memory_order_relaxed);
  }
  cells.load(c);
  // The rows whose values live elsewhere: the frame queue (its producer is pushFrame's
  // thread), the pool's fixed size, the logger.
  const FrameQueueStats q = frames.stats();
  c.frames_in = q.pushed;
  c.frames_dropped_full = q.dropped_full;
  c.frames_rejected += q.rejected_invalid;  // the cell holds the labeller's and integrator's refusals
  c.frames_dropped_no_pose = c.frames_pose_outside + c.frames_pose_gap;
  c.frame_queue_high_water = q.high_water;
  c.frame_queue_capacity = q.capacity;
  c.map_blocks_capacity = blocks_capacity;
  c.log_dropped = log.stats().dropped;
  return c;
}

}  // namespace service_detail

struct OnboardService::Impl {
  Impl(const OnboardServiceConfig& c, const ServiceDeps& d)
      : s(c, d),
        snapshot_path(::snbv::snapshotPath(c.service)),
        ingest(s),
        planning(s),
        control(s,
                c.service.frame_pose.source == FramePoseSource::kAutopilot ? &ingest.poseFeed() : nullptr) {}

  void joinAll() noexcept {
    s.stop_planning.store(true, std::memory_order_release);
    s.stop_ingest.store(true, std::memory_order_release);
    s.stop_all.store(true, std::memory_order_release);
    s.clock.cancelWaits();
    s.frames.wake();
    for (auto& t : threads) {
      if (t.joinable()) t.join();
    }
    s.clock.resetCancel();
  }

  /// Stops planning, then ingest: the map stops changing.
  void stopMapWriters() noexcept {
    s.stop_planning.store(true, std::memory_order_release);
    if (threads[index(ServiceThread::kPlanning)].joinable()) threads[index(ServiceThread::kPlanning)].join();
    s.stop_ingest.store(true, std::memory_order_release);
    s.frames.wake();
    if (threads[index(ServiceThread::kIngest)].joinable()) threads[index(ServiceThread::kIngest)].join();
  }

  /// The map snapshot (temp file + fsync + rename + directory fsync), under the map lock
  /// so that no mesh is being extracted meanwhile.
  Status saveSnapshot() noexcept {
    Status saved = Status::ok();
    if (!s.config.service.save_snapshot) return saved;
    if (snapshot_blocked) {
      saved = Status(StatusCode::kIoError,
                     "the refused snapshot at its path could not be moved aside: not replaced");
    } else {
      std::lock_guard<PiMutex> lock(s.map_mutex);
      ::mkdir(s.config.service.state_dir.c_str(), 0700);  // made at start (StateDir); kept for embedders
      saved = s.pipeline->saveMap(snapshot_path.c_str());
    }
    if (saved.isOk()) {
      s.log.log(LogLevel::kInfo, kComponent, "map snapshot saved: %s (%zu blocks)", snapshot_path.c_str(),
                s.pipeline->map().stats().blocks_in_use);
    } else {
      s.log.log(LogLevel::kError, kComponent, "map snapshot %s not saved: %.*s", snapshot_path.c_str(),
                static_cast<int>(saved.message().size()), saved.message().data());
    }
    return saved;
  }

  service_detail::ServiceState s;
  std::string snapshot_path;
  std::size_t loaded_blocks = 0;
  bool snapshot_blocked = false;  // a refused snapshot that could not be moved aside is in the way
  bool started = false;
  service_detail::IngestLoop ingest;
  service_detail::PlanningLoop planning;
  service_detail::ControlLoop control;
  std::unique_ptr<service_detail::TelemetryLoop> telemetry;  // made at create(), with the mesh mirror
  std::array<std::thread, kServiceThreadCount> threads;
};

OnboardService::OnboardService(std::unique_ptr<Impl> impl) noexcept : impl_(std::move(impl)) {}
OnboardService::~OnboardService() {
  stop();
}

Result<std::unique_ptr<OnboardService>> OnboardService::create(const OnboardServiceConfig& config,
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
  service_detail::ServiceState& st = impl->s;
  st.targets = targets;
  auto pipeline = OnboardPipeline::create(config, targets, *deps.clock);
  if (!pipeline) return Err{pipeline.error()};
  st.pipeline = std::move(pipeline).value();
  st.blocks_capacity = st.pipeline->map().stats().blocks_capacity;
  std::unique_ptr<MeshMirror> mirror;
  if (config.service.mesh_period_s > 0.0) {
    auto m = MeshMirror::create(config.mapping, config.service.mesh_max_blocks);
    if (!m) return Err{m.error()};
    mirror = std::move(m).value();
  }
  impl->telemetry = std::make_unique<service_detail::TelemetryLoop>(st, std::move(mirror));

  if (config.service.load_snapshot && ::access(impl->snapshot_path.c_str(), R_OK) == 0) {
    const Status loaded = st.pipeline->loadMap(impl->snapshot_path.c_str());
    if (loaded.isOk()) {
      impl->loaded_blocks = st.pipeline->map().stats().blocks_in_use;
      st.cells.map_blocks_in_use.store(impl->loaded_blocks);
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
    st.health_of[i] = st.health.add(toString(static_cast<ServiceThread>(i)), st.stall, now);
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
  const TimePoint now = m.s.clock.now();
  for (ThreadHealth* h : m.s.health_of) h->ping(now);
  try {
    m.threads[index(ServiceThread::kIngest)] = std::thread([&m] { m.ingest.run(); });
    m.threads[index(ServiceThread::kPlanning)] = std::thread([&m] { m.planning.run(); });
    m.threads[index(ServiceThread::kControl)] = std::thread([&m] { m.control.run(); });
    m.threads[index(ServiceThread::kTelemetry)] = std::thread([&m] { m.telemetry->run(); });
  } catch (const std::exception&) {
    m.joinAll();
    return {StatusCode::kInternal, "cannot create the service threads"};
  }
  const ThreadsConfig& t = m.s.config.service.threads;
  m.s.log.log(LogLevel::kInfo, kComponent,
              "started: ingest %.0f ms budget, planning %.0f ms, control %.1f ms every %.1f ms, telemetry "
              "every %.0f ms",
              t.ingest.budget_s * 1e3, t.planning.budget_s * 1e3, t.control.budget_s * 1e3,
              toSeconds(m.s.control_period) * 1e3, toSeconds(m.s.telemetry_period) * 1e3);
  return Status::ok();
}

bool OnboardService::pushFrame(const DepthImage& depth, const InstanceMasks& masks) noexcept {
  return impl_->s.frames.push(depth, masks);
}

Status OnboardService::shutdown() noexcept {
  Impl& m = *impl_;
  if (!m.started) return Status::ok();
  // 1. Hold: the control thread streams a hold at the current pose from its next cycle.
  m.s.hold_requested.store(true, std::memory_order_release);
  for (int i = 0; i < 10 && !m.s.hold_sent.load(std::memory_order_acquire); ++i) {
    if (!m.s.clock.waitUntil(m.s.clock.now() + m.s.control_period)) break;
  }
  // 2. Stop planning, then ingest; 3. the snapshot.
  m.stopMapWriters();
  const Status saved = m.saveSnapshot();
  // What the link went through, once (the same counters are in the telemetry).
  const ServiceCounters c = m.s.counters();
  m.s.log.log(LogLevel::kInfo, kComponent,
              "autopilot link: lost %llu times, recovered %llu, bus re-joined %llu times",
              static_cast<unsigned long long>(c.link_losses),
              static_cast<unsigned long long>(c.link_recoveries),
              static_cast<unsigned long long>(c.bus_reconnects));
  // 4. Tell the service manager, then stop streaming.
  m.s.deps.notifier->stopping();
  m.joinAll();
  m.s.log.drain();
  return saved;
}

void OnboardService::stop() noexcept {
  if (impl_ && impl_->started) impl_->joinAll();
}

ServiceCounters OnboardService::counters() const noexcept {
  return impl_->s.counters();
}
MissionStatus OnboardService::status() const noexcept {
  return impl_->s.status();
}
bool OnboardService::missionDone() const noexcept {
  return impl_->s.done.load(std::memory_order_relaxed);
}
const std::string& OnboardService::snapshotPath() const noexcept {
  return impl_->snapshot_path;
}
std::size_t OnboardService::loadedBlocks() const noexcept {
  return impl_->loaded_blocks;
}

void OnboardService::injectStall(ServiceThread thread, Duration duration) noexcept {
  impl_->s.stall_ns[index(thread)].store(duration.count(), std::memory_order_relaxed);
}

}  // namespace snbv
