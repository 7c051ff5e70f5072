// The threaded service against the SIL world in real time, in this process: the world's
// camera frames enter through pushFrame(), setpoints fly over the emulated CAN bus to the
// emulated autopilot. Proves the fixed-memory claims per thread (AllocationCounter's
// per-thread counts, read from the service's own threads through the CycleObserver hook)
// and that a stalled thread stops the watchdog.
#include <gtest/gtest.h>

#include <array>
#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "../firmware_bridge/stream_pair.hpp"
#include "sil_world.hpp"
#include "snbv/config/loader.hpp"
#include "snbv/firmware_bridge/emulated_bus.hpp"
#include "snbv/onboard_config/onboard_config.hpp"
#include "snbv/service/config_schema.hpp"
#include "snbv/service/frame_queue.hpp"
#include "snbv/service/service.hpp"
#include "snbv/testing/allocation_counter.hpp"
#include "snbv/testing/slow_build.hpp"

namespace snbv {
namespace {

using namespace std::chrono_literals;
using snbv::testing::threadAllocations;

// Sanitizer builds run the same checks on a slower machine: budgets and timeouts scaled,
// a slower camera, fewer cycles expected. The allocation and race checks are unchanged.
constexpr double kScale = snbv::testing::slowdown(5.0, 2.0);
constexpr bool kSlowBuild = kScale > 1.0;

double envSeconds(const char* name, double fallback) {
  const char* v = std::getenv(name);
  return v != nullptr ? std::atof(v) : fallback;
}

OnboardConfig silConfig() {
  auto loaded = loadOnboardConfig(std::string(SNBV_SOURCE_DIR) + "/config/sil_onboard.yaml",
                                  std::string(SNBV_SOURCE_DIR) + "/config/planner/snbv.yaml");
  EXPECT_TRUE(loaded) << (loaded ? "" : std::string(loaded.error().message()));
  OnboardConfig c = loaded ? std::move(loaded).value() : OnboardConfig{};
  c.service.load_snapshot = false;
  c.service.save_snapshot = false;
  c.service.mesh_period_s = 2.0;
  c.service.threads.planning.budget_s *= kScale;
  c.service.threads.ingest.budget_s *= kScale;
  c.service.stall_timeout_s *= kScale;
  c.service.max_frame_age_s *= kScale * kScale;
  c.link.autopilot_timeout_s *= kScale;
  return c;
}

/// Thread-safe record of notifications with their times.
class RecordingNotifier final : public Notifier {
 public:
  explicit RecordingNotifier(const Clock& clock) : clock_(clock) {}
  void ready() noexcept override { add("READY=1"); }
  void status(std::string_view t) noexcept override { add("STATUS=" + std::string(t)); }
  void watchdog() noexcept override { add("WATCHDOG=1"); }
  void stopping() noexcept override { add("STOPPING=1"); }
  std::vector<std::pair<double, std::string>> messages() {
    std::lock_guard lock(mutex_);
    return messages_;
  }

 private:
  void add(std::string m) {
    std::lock_guard lock(mutex_);
    messages_.emplace_back(toSeconds(clock_.now()), std::move(m));
  }
  const Clock& clock_;
  std::mutex mutex_;
  std::vector<std::pair<double, std::string>> messages_;
};

/// Per-thread heap use, read on the service's threads at each cycle stage. Each field is
/// written by one service thread only and read by the test after the threads are joined.
class AllocationObserver final : public CycleObserver {
 public:
  static constexpr std::uint64_t kWarmupFrames = kSlowBuild ? 3 : 10;
  static constexpr std::uint64_t kWarmupControl = 200;

  void onCycle(ServiceThread thread, CycleStage stage) noexcept override {
    const std::uint64_t now = threadAllocations();
    switch (thread) {
      case ServiceThread::kIngest:
        if (stage == CycleStage::kBegin) {
          if (ingest_cycles > kWarmupFrames) ingest_between += now - ingest_mark;
          ingest_mark = now;
        } else if (stage == CycleStage::kLabelled) {
          if (ingest_cycles >= kWarmupFrames) label_allocations += now - ingest_mark;
          ingest_mark = now;
        } else {
          if (ingest_cycles >= kWarmupFrames) {
            mapping_allocations += now - ingest_mark;
            ++ingest_measured;
          }
          ingest_mark = now;
          ++ingest_cycles;
        }
        break;
      case ServiceThread::kControl:
        if (stage != CycleStage::kEnd) break;
        if (control_cycles == kWarmupControl) control_mark = now;
        if (control_cycles > kWarmupControl) control_allocations = now - control_mark;
        ++control_cycles;
        break;
      case ServiceThread::kPlanning:
        if (stage == CycleStage::kBegin) {
          plan_counter.emplace();
        } else if (stage == CycleStage::kEnd && plan_counter) {
          const std::uint64_t n = plan_counter->count();
          const std::uint64_t b = plan_counter->bytes();
          plan_allocations_max = std::max(plan_allocations_max, n);
          plan_bytes_max = std::max(plan_bytes_max, b);
          plan_allocations_total += n;
          ++plans;
        }
        break;
      case ServiceThread::kTelemetry: break;
    }
  }

  std::uint64_t ingest_cycles = 0, ingest_measured = 0, ingest_mark = 0;
  std::uint64_t mapping_allocations = 0, label_allocations = 0, ingest_between = 0;
  std::uint64_t control_cycles = 0, control_mark = 0, control_allocations = 0;
  std::optional<snbv::testing::AllocationCounter> plan_counter;
  std::uint64_t plans = 0, plan_allocations_max = 0, plan_bytes_max = 0, plan_allocations_total = 0;
};

enum class Wire { kDroneCan, kUdp, kSerial };

// The service flying the SIL world in real time through one transport (DroneCAN on the
// emulated bus with ArduPilot; UDP on 127.0.0.1 or a pty pair with PX4), counting the heap
// allocations of each thread's cycles after warm-up.
void checkAllocationsAndRss(Wire wire, double run_s) {
  ASSERT_TRUE(snbv::testing::countingActive());
  snbv::testing::TempDir dir;
  ASSERT_FALSE(dir.path().empty());
  OnboardConfig cfg = silConfig();
  cfg.service.threads.control.period_s = 0.005;  // 200 Hz: thousands of control cycles
  cfg.service.threads.control.budget_s = 0.004;
  std::unique_ptr<snbv::testing::UdpPair> udp;
  std::unique_ptr<snbv::testing::SerialPair> serial;
  LinkTransport* companion_stream = nullptr;
  snbv::testing::SilWorldOptions wo{"collapsed_room", kSlowBuild ? 2.0 : 10.0, 200.0, dir.path()};
  if (wire == Wire::kUdp) {
    udp = std::make_unique<snbv::testing::UdpPair>();
    ASSERT_TRUE(udp->opened);
    companion_stream = udp->companion.get();
    wo.autopilot_stream = udp->autopilot.get();
  } else if (wire == Wire::kSerial) {
    serial = std::make_unique<snbv::testing::SerialPair>(921600);
    ASSERT_TRUE(serial->opened);
    companion_stream = serial->companion.get();
    wo.autopilot_stream = serial->autopilot.get();
  }
  if (companion_stream != nullptr) {
    cfg.link.transport = wire == Wire::kUdp ? LinkTransportKind::kUdp : LinkTransportKind::kSerial;
    cfg.link.autopilot = AutopilotKind::kPx4;
    wo.px4 = true;
  }
  std::string error;
  auto world = snbv::testing::SilWorld::create(wo, cfg, error);
  ASSERT_TRUE(world) << error;

  SteadyClock clock;
  EmulatedBusPort bus(clock, companion_stream == nullptr ? world->hubPath() : dir.path() + "/unused-hub",
                      dir.path() + "/companion");
  FdLogSink sink(2);
  Logger log(clock, sink, 1024, LogLevel::kWarn);
  RecordingNotifier notifier(clock);
  NullTelemetry telemetry;
  AllocationObserver observer;
  ServiceDeps deps{&clock,    companion_stream == nullptr ? &bus : nullptr,
                   &notifier, &telemetry,
                   &log,      1s,
                   &observer, companion_stream};
  auto service_r = OnboardService::create(cfg, deps);
  ASSERT_TRUE(service_r) << service_r.error().message();
  OnboardService& service = *service_r.value();
  ASSERT_TRUE(
      world->start([&](const DepthImage& d, const InstanceMasks& m) { (void)service.pushFrame(d, m); }));
  if (companion_stream == nullptr) {
    ASSERT_TRUE(bus.open().isOk());
  }
  ASSERT_TRUE(service.start().isOk());

  // RSS after warm-up (maps touched, planner and labeller buffers grown) and at the end.
  std::this_thread::sleep_for(fromSeconds(run_s * 0.3));
  const std::size_t rss_warm = snbv::testing::residentBytes();
  std::this_thread::sleep_for(fromSeconds(run_s * 0.7));
  const std::size_t rss_end = snbv::testing::residentBytes();
  world->stop();  // no frame arrives after this
  const ServiceCounters c = service.counters();
  service.stop();

  const auto& in = c.cycles[0];
  const auto& pl = c.cycles[1];
  const auto& co = c.cycles[2];
  std::printf(
      "service SIL (%s) %.0f s: %llu frames in, %llu integrated, %llu dropped full, %llu stale, %llu "
      "rejected; "
      "%llu control cycles, %llu plans (%llu flown, %llu hold, %llu overrun); map %zu/%zu blocks; link %s\n",
      wire == Wire::kUdp      ? "px4, udp"
      : wire == Wire::kSerial ? "px4, pty"
                              : "ardupilot, dronecan",
      run_s, static_cast<unsigned long long>(c.frames_in),
      static_cast<unsigned long long>(c.frames_integrated),
      static_cast<unsigned long long>(c.frames_dropped_full),
      static_cast<unsigned long long>(c.frames_dropped_stale),
      static_cast<unsigned long long>(c.frames_rejected), static_cast<unsigned long long>(co.cycles),
      static_cast<unsigned long long>(c.plans), static_cast<unsigned long long>(c.plans_published),
      static_cast<unsigned long long>(c.plans_hold), static_cast<unsigned long long>(c.plans_overrun),
      c.map_blocks_in_use, c.map_blocks_capacity, toString(c.link_state));
  std::printf(
      "heap after warm-up: mapping stage %llu over %llu frames, between frames %llu, control %llu over %llu "
      "cycles; labelling (OpenCV) %.1f per frame; planner max %llu allocations / %.0f kB per plan (%llu "
      "plans, "
      "mean %.0f)\n",
      static_cast<unsigned long long>(observer.mapping_allocations),
      static_cast<unsigned long long>(observer.ingest_measured),
      static_cast<unsigned long long>(observer.ingest_between),
      static_cast<unsigned long long>(observer.control_allocations),
      static_cast<unsigned long long>(observer.control_cycles - AllocationObserver::kWarmupControl - 1),
      observer.ingest_measured
          ? static_cast<double>(observer.label_allocations) / static_cast<double>(observer.ingest_measured)
          : 0.0,
      static_cast<unsigned long long>(observer.plan_allocations_max),
      static_cast<double>(observer.plan_bytes_max) / 1024.0, static_cast<unsigned long long>(observer.plans),
      observer.plans
          ? static_cast<double>(observer.plan_allocations_total) / static_cast<double>(observer.plans)
          : 0.0);
  std::printf("RSS after warm-up %.1f MiB, at the end %.1f MiB (%+.2f MiB)\n",
              static_cast<double>(rss_warm) / 1048576.0, static_cast<double>(rss_end) / 1048576.0,
              (static_cast<double>(rss_end) - static_cast<double>(rss_warm)) / 1048576.0);
  std::printf(
      "cycle p50/p99/max ms: ingest %.2f/%.2f/%.2f, planning %.1f/%.1f/%.1f, control %.3f/%.3f/%.3f\n",
      in.p50_s * 1e3, in.p99_s * 1e3, in.max_s * 1e3, pl.p50_s * 1e3, pl.p99_s * 1e3, pl.max_s * 1e3,
      co.p50_s * 1e3, co.p99_s * 1e3, co.max_s * 1e3);

  // It flew: frames mapped, plans made, setpoints through the link to the autopilot.
  EXPECT_GT(observer.ingest_measured, kSlowBuild ? 3u : 20u);
  EXPECT_GT(observer.control_cycles, kSlowBuild ? 500u : 1000u);
  EXPECT_GT(c.map_blocks_in_use, 0u);
  EXPECT_GT(c.plans, 0u);
  EXPECT_GT(c.setpoints_sent + c.hold_setpoints + (kSlowBuild ? c.setpoints_refused : 0u), 100u);
  if (!kSlowBuild) {
    EXPECT_GT(world->autopilotSetpoints(), 10u);
  }
  // Every frame is accounted for: integrated, dropped by a rule, rejected, or still queued.
  // (dropped_no_pose: frames before TIMESYNC mapped the autopilot's clock, poses from its stream.)
  EXPECT_LE(c.frames_integrated + c.frames_dropped_stale + c.frames_rejected + c.frames_dropped_no_pose,
            c.frames_in);
  EXPECT_GE(c.frames_integrated + c.frames_dropped_stale + c.frames_rejected + c.frames_dropped_no_pose +
                c.frame_queue_capacity,
            c.frames_in);
  EXPECT_EQ(world->frames(), c.frames_in + c.frames_dropped_full);
  // Fixed memory.
  EXPECT_EQ(observer.mapping_allocations, 0u);
  EXPECT_EQ(observer.ingest_between, 0u);
  EXPECT_EQ(observer.control_allocations, 0u);
  // OpenCV's connected components (perception's own bound) and OMPL's tree, bounded.
  EXPECT_LE(observer.label_allocations, 8u * observer.ingest_measured);
  EXPECT_LE(observer.plan_allocations_max,
            64u * static_cast<std::uint64_t>(cfg.planning.rrt.max_nodes) + 4096u);
  // RSS flat: no growth beyond allocator noise once warmed up. Not under ASan: its
  // quarantine keeps every freed block (OpenCV's per-frame one, the planner's) resident for
  // a while, so RSS grows there by design. Not under TSan: its shadow memory (several bytes
  // per byte) appears when a page of the preallocated maps and planner buffers is first
  // touched, as the vehicle reaches new space (0.4 MiB over the 4 MiB allowance seen
  // there). The plain builds check it.
#if !defined(__SANITIZE_ADDRESS__) && !defined(__SANITIZE_THREAD__)
  EXPECT_LE(rss_end, rss_warm + 4u * 1024u * 1024u);
#endif
}

TEST(ServiceSil, MappingAndControlThreadsAllocateNothingAfterWarmupAndRssStaysFlat) {
  checkAllocationsAndRss(Wire::kDroneCan, envSeconds("SNBV_SERVICE_RUN_S", 20.0));
}

// The same over MAVLink byte streams with PX4 (shorter: the transport is what differs).
TEST(ServiceSil, NothingAllocatedPerCycleOverUdpWithPx4) {
  checkAllocationsAndRss(Wire::kUdp, envSeconds("SNBV_SERVICE_STREAM_RUN_S", 8.0));
}
TEST(ServiceSil, NothingAllocatedPerCycleOverAUartWithPx4) {
  checkAllocationsAndRss(Wire::kSerial, envSeconds("SNBV_SERVICE_STREAM_RUN_S", 8.0));
}

TEST(ServiceSil, AStalledThreadStopsTheWatchdogAndItResumesAfter) {
  snbv::testing::TempDir dir;
  ASSERT_FALSE(dir.path().empty());
  OnboardConfig cfg = silConfig();
  cfg.service.stall_timeout_s = 0.3 * kScale;
  cfg.service.threads.telemetry.period_s = 0.02;
  cfg.service.threads.telemetry.budget_s = 0.02;
  cfg.service.mesh_period_s = 0.0;
  // No world: the link stays down, which the watchdog does not care about.
  EmulatedBusHub hub(dir.path() + "/hub");
  ASSERT_TRUE(hub.open().isOk());
  ASSERT_TRUE(hub.start().isOk());
  SteadyClock clock;
  EmulatedBusPort bus(clock, dir.path() + "/hub", dir.path() + "/companion");
  ASSERT_TRUE(bus.open().isOk());
  FdLogSink sink(2);
  Logger log(clock, sink, 256, LogLevel::kError);
  RecordingNotifier notifier(clock);
  NullTelemetry telemetry;
  // WATCHDOG=1 every 100 ms (× kScale).
  ServiceDeps deps{&clock,     &bus, &notifier,
                   &telemetry, &log, std::chrono::duration_cast<Duration>(200ms * kScale),
                   nullptr};
  auto service_r = OnboardService::create(cfg, deps);
  ASSERT_TRUE(service_r);
  OnboardService& service = *service_r.value();
  ASSERT_TRUE(service.start().isOk());
  std::this_thread::sleep_for(600ms * kScale);
  const double stall_at = toSeconds(clock.now());
  service.injectStall(ServiceThread::kControl, std::chrono::duration_cast<Duration>(1200ms * kScale));
  std::this_thread::sleep_for(2000ms * kScale);
  const double end = toSeconds(clock.now());
  const ServiceCounters c = service.counters();
  service.stop();
  hub.stop();

  int before = 0, during = 0, after = 0;
  for (const auto& [t, m] : notifier.messages()) {
    if (m != "WATCHDOG=1") continue;
    if (t < stall_at) ++before;
    // The control thread goes silent at its next cycle (≤ 20 ms after), is stuck once
    // silent for 0.3 s, and pings again 1.2 s after it went silent.
    if (t > stall_at + 0.35 * kScale && t < stall_at + 1.15 * kScale) ++during;
    if (t > stall_at + 1.35 * kScale && t < end) ++after;
  }
  EXPECT_GE(before, 4);
  EXPECT_EQ(during, 0);
  EXPECT_GE(after, 3);
  EXPECT_GT(c.watchdog_withheld, 0u);
}

// Issue 15 point 5: a companion that boots before the autopilot (bench, slow boot) is up:
// READY=1 at once, the link's state in STATUS= and the counters, the watchdog fed. Before,
// READY=1 waited for the autopilot and systemd restarted the service until it gave up.
TEST(ServiceSil, Issue15ReadyWithoutTheAutopilotLinkStateInStatusAndWatchdogFed) {
  snbv::testing::TempDir dir;
  ASSERT_FALSE(dir.path().empty());
  OnboardConfig cfg = silConfig();
  cfg.service.mesh_period_s = 0.0;
  EmulatedBusHub hub(dir.path() + "/hub");
  ASSERT_TRUE(hub.open().isOk());
  ASSERT_TRUE(hub.start().isOk());
  SteadyClock clock;
  EmulatedBusPort bus(clock, dir.path() + "/hub", dir.path() + "/companion");
  ASSERT_TRUE(bus.open().isOk());
  FdLogSink sink(2);
  Logger log(clock, sink, 256, LogLevel::kError);
  RecordingNotifier notifier(clock);
  NullTelemetry telemetry;
  ServiceDeps deps{&clock,     &bus, &notifier,
                   &telemetry, &log, std::chrono::duration_cast<Duration>(200ms * kScale),
                   nullptr};
  auto service_r = OnboardService::create(cfg, deps);
  ASSERT_TRUE(service_r);
  OnboardService& service = *service_r.value();
  const double started = toSeconds(clock.now());
  ASSERT_TRUE(service.start().isOk());
  std::this_thread::sleep_for(1500ms * kScale);  // no autopilot on the bus at all
  const ServiceCounters c = service.counters();
  const MissionStatus st = service.status();
  service.stop();
  hub.stop();
  double ready_at = -1.0;
  int watchdogs = 0;
  bool status_down = false;
  for (const auto& [t, m] : notifier.messages()) {
    if (m == "READY=1" && ready_at < 0) ready_at = t;
    if (m == "WATCHDOG=1") ++watchdogs;
    if (m.rfind("STATUS=", 0) == 0 && m.find("link down") != std::string::npos) status_down = true;
  }
  ASSERT_GE(ready_at, 0.0) << "READY=1 must not wait for the autopilot";
  EXPECT_LT(ready_at - started, 0.5 * kScale);
  EXPECT_TRUE(status_down);
  EXPECT_GE(watchdogs, 5);
  EXPECT_TRUE(st.ready);
  EXPECT_EQ(st.link, LinkState::kDown);
  EXPECT_EQ(c.link_state, LinkState::kDown);
  EXPECT_EQ(c.watchdog_withheld, 0u);
}

// The service flying the collapsed room in the SIL world over the emulated bus (mesh off),
// as the Issue 15 fault tests start it, with a wait on its own clock scaled for the build.
struct FlyingService {
  snbv::testing::TempDir dir;
  OnboardConfig cfg = silConfig();
  std::string error;
  std::unique_ptr<snbv::testing::SilWorld> world;
  SteadyClock clock;
  std::optional<EmulatedBusPort> bus;
  FdLogSink sink{2};
  std::optional<Logger> log;
  std::optional<RecordingNotifier> notifier;
  NullTelemetry telemetry;
  std::unique_ptr<OnboardService> service;

  /// World, bus and service up and flying; false with `error` saying what did not start.
  bool start() {
    if (dir.path().empty()) return fail("no temporary folder");
    cfg.service.mesh_period_s = 0.0;
    world = snbv::testing::SilWorld::create({"collapsed_room", kSlowBuild ? 2.0 : 5.0, 200.0, dir.path()},
                                            cfg, error);
    if (!world) return false;
    bus.emplace(clock, world->hubPath(), dir.path() + "/companion");
    log.emplace(clock, sink, 1024, LogLevel::kError);
    notifier.emplace(clock);
    ServiceDeps deps{&clock, &*bus, &*notifier, &telemetry, &*log, 1s, nullptr};
    auto created = OnboardService::create(cfg, deps);
    if (!created) return fail(std::string(created.error().message()));
    service = std::move(created).value();
    if (!world->start(
            [this](const DepthImage& d, const InstanceMasks& m) { (void)service->pushFrame(d, m); })) {
      return fail("the SIL world did not start");
    }
    if (!bus->open().isOk()) return fail("the bus did not open");
    return service->start().isOk() || fail("the service did not start");
  }
  /// Polls `pred` every `period` until it holds or limit_s (scaled for the build) passes.
  template <class Pred>
  bool waitFor(Pred pred, double limit_s, std::chrono::milliseconds period) {
    const TimePoint end = clock.now() + fromSeconds(limit_s * kScale);
    while (clock.now() < end) {
      if (pred()) return true;
      std::this_thread::sleep_for(period);
    }
    return false;
  }

 private:
  bool fail(std::string what) {
    error = std::move(what);
    return false;
  }
};

// Issue 15 fault test: the pilot switches out of GUIDED mid-trajectory (LOITER) and back.
// While out the service flies nothing and plans nothing; back in GUIDED the first setpoint
// the autopilot takes is a hold where the vehicle is (no point of the old trajectory), and
// the planner replans from there before the service flies again.
TEST(ServiceSil, Issue15PilotLeavesGuidedMidTrajectoryAndComesBackTheServiceReplans) {
  FlyingService f;
  ASSERT_TRUE(f.start()) << f.error;
  OnboardService& service = *f.service;
  auto& world = f.world;
  auto waitFor = [&](auto pred, double limit_s) { return f.waitFor(pred, limit_s, 20ms); };
  // Flying a trajectory.
  ASSERT_TRUE(
      waitFor([&] { return service.counters().setpoints_sent > 40 && !service.status().holding; }, 20.0));
  world->pilotSetMode(sim::CopterMode::kLoiter);
  ASSERT_TRUE(waitFor([&] { return service.status().link == LinkState::kStandby; }, 2.0));
  const std::uint64_t accepted_out = world->autopilotSetpoints();
  const std::uint64_t plans_out = service.counters().plans;
  std::this_thread::sleep_for(fromSeconds(1.5 * kScale));
  EXPECT_EQ(world->autopilotSetpoints(), accepted_out);  // the pilot flies
  EXPECT_EQ(service.counters().plans, plans_out);        // planning paused
  EXPECT_EQ(service.counters().link_control_losses, 1u);
  const std::uint64_t published = service.counters().plans_published;
  world->pilotSetMode(sim::CopterMode::kGuided);
  ASSERT_TRUE(waitFor([&] { return service.status().link == LinkState::kHolding; }, 2.0));
  ASSERT_TRUE(waitFor([&] { return service.status().link == LinkState::kUp; }, 10.0));  // replanned
  Eigen::Vector3d at_return, first;
  ASSERT_TRUE(waitFor([&] { return world->firstSetpointAfterGuided(at_return, first); }, 2.0));
  EXPECT_LT((first - at_return).norm(), 0.15)
      << "first setpoint " << first.transpose() << " vehicle " << at_return.transpose();
  ASSERT_TRUE(waitFor([&] { return service.counters().plans_published > published; }, 10.0));
  const ServiceCounters c = service.counters();
  world->stop();
  service.stop();
  EXPECT_GE(c.link_recoveries, 1u);
  EXPECT_EQ(c.link_losses, 0u);
}

// Issue 15: on an onboard fault (here the planning thread stuck past stall_timeout_s) the
// control thread sends a hold at the current position first and flies nothing else until
// every thread is alive again; ArduPilot would not stop the vehicle for us.
TEST(ServiceSil, Issue15OnAnOnboardFaultTheFirstThingSentIsAHold) {
  FlyingService f;
  ASSERT_TRUE(f.start()) << f.error;
  OnboardService& service = *f.service;
  auto& world = f.world;
  const OnboardConfig& cfg = f.cfg;
  auto waitFor = [&](auto pred, double limit_s) { return f.waitFor(pred, limit_s, 10ms); };
  ASSERT_TRUE(
      waitFor([&] { return service.counters().setpoints_sent > 40 && !service.status().holding; }, 20.0));
  EXPECT_EQ(service.counters().failure_holds, 0u);
  const double stall_s = cfg.service.stall_timeout_s * 2.0;
  service.injectStall(ServiceThread::kPlanning, fromSeconds(stall_s));
  ASSERT_TRUE(waitFor([&] { return service.counters().failure_holds > 0; }, stall_s));
  EXPECT_TRUE(waitFor([&] { return service.status().holding; }, 0.2));
  const std::uint64_t sent = service.counters().setpoints_sent;
  std::this_thread::sleep_for(fromSeconds(0.3 * kScale));
  EXPECT_EQ(service.counters().setpoints_sent, sent);  // no trajectory point while faulty
  // Alive again: it plans and flies on.
  const std::uint64_t published = service.counters().plans_published;
  EXPECT_TRUE(waitFor([&] { return service.counters().plans_published > published; }, stall_s + 10.0));
  const ServiceCounters c = service.counters();
  world->stop();
  service.stop();
  EXPECT_EQ(c.failure_holds, 1u);
  EXPECT_EQ(c.link_losses, 0u);
}

TEST(FrameQueue, DropsAtAFullQueueAndRejectsOversizedFrames) {
  FrameQueue q(2, 16, 16);  // 3 slots
  std::vector<float> depth(16, 1.0f);
  std::vector<std::uint8_t> mask(16, kNoMask);
  DepthImage d;
  d.intrinsics = {4, 4, 2, 2, 2, 2};
  d.depth_m = depth.data();
  InstanceMasks m;
  m.intrinsics = {4, 4, 2, 2, 2, 2};
  m.mask_index = mask.data();
  snbv::testing::AllocationCounter heap;
  const bool a = q.push(d, m), b = q.push(d, m), c = q.push(d, m), full = q.push(d, m);
  FrameQueue::Slot* s = q.pop();
  q.release(s);
  const bool again = q.push(d, m);
  DepthImage big = d;
  big.intrinsics.width_px = 8;
  const bool oversized = q.push(big, m);
  const auto allocations = heap.count();
  EXPECT_TRUE(a && b && c && again);
  EXPECT_FALSE(full);
  EXPECT_FALSE(oversized);
  ASSERT_NE(s, nullptr);
  EXPECT_EQ(s->depth.depth_m, s->depth_m.data());  // the slot's own copy
  EXPECT_EQ(q.stats().dropped_full, 1u);
  EXPECT_EQ(q.stats().rejected_invalid, 1u);
  EXPECT_EQ(q.stats().high_water, 3u);
  EXPECT_EQ(allocations, 0u);
}

}  // namespace
}  // namespace snbv
