// snbv_service_benchmark: per-thread cycle times of a SIL mission with every service
// thread running, in real time, against their budgets. The world (ray-cast camera,
// multirotor dynamics, emulated autopilot on the emulated CAN bus) runs on its own thread
// in this process; the service is the one snbv_onboard runs, fed through pushFrame().
// Not a test: it prints a table.
//
//   snbv_service_benchmark [--seconds 60] [--scene collapsed_room] [--camera-hz 5]
//                          [--config config/sil_onboard.yaml] [--planner config/planner/snbv.yaml]
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <thread>

#include "sil_world.hpp"
#include "snbv/config/loader.hpp"
#include "snbv/firmware_bridge/emulated_bus.hpp"
#include "snbv/onboard_config/onboard_config.hpp"
#include "snbv/service/config_schema.hpp"
#include "snbv/service/service.hpp"
#include "snbv/version/cli.hpp"

using namespace snbv;

int main(int argc, char** argv) {
  double seconds = 60.0;
  double camera_hz = 5.0;
  std::string scene = "collapsed_room";
  std::string config_path = std::string(SNBV_SOURCE_DIR) + "/config/sil_onboard.yaml";
  std::string planner_path = std::string(SNBV_SOURCE_DIR) + "/config/planner/snbv.yaml";
  CLI::App app{"the onboard service in real time against the SIL world", "snbv_service_benchmark"};
  app.add_option("--seconds", seconds)->check(snbv::cli::finiteIn(1.0, 3600.0, "s"));
  app.add_option("--scene", scene);
  app.add_option("--camera-hz", camera_hz)->check(snbv::cli::finiteIn(0.1, 60.0, "Hz"));
  app.add_option("--config", config_path);
  app.add_option("--planner", planner_path);
  if (const auto status = snbv::cli::parse(app, argc, argv)) return *status;
  auto loaded = loadOnboardConfig(config_path, planner_path);
  if (!loaded) {
    std::fprintf(stderr, "%s\n", std::string(loaded.error().message()).c_str());
    return 2;
  }
  OnboardConfig cfg = std::move(loaded).value();
  cfg.service.load_snapshot = false;
  cfg.service.save_snapshot = false;
  snbv::testing::TempDir dir;
  std::string error;
  auto world = snbv::testing::SilWorld::create({scene, camera_hz, 200.0, dir.path()}, cfg, error);
  if (!world) {
    std::fprintf(stderr, "world: %s\n", error.c_str());
    return 3;
  }
  SteadyClock clock;
  EmulatedBusPort bus(clock, world->hubPath(), dir.path() + "/companion");
  FdLogSink sink(2);
  Logger log(clock, sink, 1024, LogLevel::kWarn);
  SystemdNotifier notifier;  // no NOTIFY_SOCKET: no-op
  NullTelemetry telemetry;
  ServiceDeps deps{&clock, &bus, &notifier, &telemetry, &log, Duration::zero(), nullptr};
  auto service_r = OnboardService::create(cfg, deps);
  if (!service_r) {
    std::fprintf(stderr, "service: %s\n", std::string(service_r.error().message()).c_str());
    return 3;
  }
  OnboardService& service = *service_r.value();
  if (!world->start([&](const DepthImage& d, const InstanceMasks& m) { (void)service.pushFrame(d, m); }) ||
      !bus.open().isOk() || !service.start().isOk()) {
    std::fprintf(stderr, "cannot start\n");
    return 3;
  }
  const auto start = std::chrono::steady_clock::now();
  double found_at_s = -1.0;
  while (std::chrono::steady_clock::now() - start < std::chrono::duration<double>(seconds) &&
         !service.missionDone()) {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    if (found_at_s < 0.0 && service.status().mode != planning::Mode::kSearch) {
      found_at_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    }
    log.drain();
  }
  const double ran_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  world->stop();
  const ServiceCounters c = service.counters();
  const MissionStatus st = service.status();
  service.stop();
  log.drain();

  std::printf("SIL mission '%s', %.1f s real time, camera %.0f Hz, %u CPUs; %s\n", scene.c_str(), ran_s,
              camera_hz, std::thread::hardware_concurrency(),
              found_at_s >= 0.0 ? "target found" : "target not found");
  if (found_at_s >= 0.0)
    std::printf("target found (acquisition began) after %.1f s; final mode %s\n", found_at_s,
                toString(st.mode));
  std::printf("\n%-10s %-22s %9s %8s %9s %9s %9s %9s\n", "thread", "trigger", "budget_ms", "cycles", "p50_ms",
              "p99_ms", "max_ms", "overruns");
  const ThreadsConfig& t = cfg.service.threads;
  const ThreadConfig* rows[] = {&t.ingest, &t.planning, &t.control, &t.telemetry};
  const char* triggers[] = {"frame arrives", "trajectory end", "period", "period"};
  for (std::size_t i = 0; i < kServiceThreadCount; ++i) {
    const CycleSnapshot& s = c.cycles[i];
    char trig[32];
    if (rows[i]->period_s > 0.0)
      std::snprintf(trig, sizeof trig, "every %.0f ms", rows[i]->period_s * 1e3);
    else
      std::snprintf(trig, sizeof trig, "%s", triggers[i]);
    std::printf("%-10s %-22s %9.1f %8llu %9.3f %9.3f %9.3f %5llu (%.1f%%)\n",
                toString(static_cast<ServiceThread>(i)), trig, rows[i]->budget_s * 1e3,
                static_cast<unsigned long long>(s.cycles), s.p50_s * 1e3, s.p99_s * 1e3, s.max_s * 1e3,
                static_cast<unsigned long long>(s.overruns),
                s.cycles ? 100.0 * static_cast<double>(s.overruns) / static_cast<double>(s.cycles) : 0.0);
  }
  std::printf(
      "\nframes: %llu rendered, %llu in, %llu integrated, %llu dropped (queue full), %llu dropped (stale), "
      "%llu rejected; queue high-water %zu of %zu\n",
      static_cast<unsigned long long>(world->frames()), static_cast<unsigned long long>(c.frames_in),
      static_cast<unsigned long long>(c.frames_integrated),
      static_cast<unsigned long long>(c.frames_dropped_full),
      static_cast<unsigned long long>(c.frames_dropped_stale),
      static_cast<unsigned long long>(c.frames_rejected), c.frame_queue_high_water, c.frame_queue_capacity);
  std::printf(
      "map: %zu of %zu blocks (high-water %zu); map lock: longest wait %.1f ms, longest planner snapshot "
      "%.1f ms\n",
      c.map_blocks_in_use, c.map_blocks_capacity, c.map_blocks_high_water, c.map_lock_wait_max_s * 1e3,
      c.plan_snapshot_max_s * 1e3);
  std::printf(
      "plans: %llu (%llu flown, %llu hold, %llu overrun, previous kept); setpoints %llu + %llu holds, %llu "
      "refused; "
      "control periods missed %llu; link %s, %llu losses; CAN rings high-water tx %zu rx %zu\n",
      static_cast<unsigned long long>(c.plans), static_cast<unsigned long long>(c.plans_published),
      static_cast<unsigned long long>(c.plans_hold), static_cast<unsigned long long>(c.plans_overrun),
      static_cast<unsigned long long>(c.setpoints_sent), static_cast<unsigned long long>(c.hold_setpoints),
      static_cast<unsigned long long>(c.setpoints_refused),
      static_cast<unsigned long long>(c.control_missed_periods), toString(c.link_state),
      static_cast<unsigned long long>(c.link_losses), c.bus_tx_high_water, c.bus_rx_high_water);
  std::printf(
      "mesh: %llu published, %llu copy steps put off (map busy), %llu blocks left out; longest map lock hold "
      "of a mesh copy step %.2f ms\n",
      static_cast<unsigned long long>(c.meshes), static_cast<unsigned long long>(c.meshes_skipped),
      static_cast<unsigned long long>(c.mesh_blocks_truncated), c.mesh_lock_hold_max_s * 1e3);
  return 0;
}
