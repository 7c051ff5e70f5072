// snbv_onboard as systemd runs it: a child process started from its config file, with a
// fake service manager (an AF_UNIX datagram socket named by NOTIFY_SOCKET, WATCHDOG_USEC
// set) and the SIL world (emulated autopilot on the emulated CAN bus) in this process.
// Mid-mission (map snapshot loaded, link up, a trajectory flown) it gets SIGTERM; it must
// exit 0 within the unit's stop timeout, having sent STOPPING=1 and saved a snapshot that
// loads. Checks READY, STATUS and the WATCHDOG cadence on the way.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "sil_world.hpp"
#include "snbv/config/loader.hpp"
#include "snbv/firmware_bridge/udp_transport.hpp"
#include "snbv/mapping/snapshot.hpp"
#include "snbv/onboard_config/onboard_config.hpp"
#include "snbv/service/config_schema.hpp"
#include "snbv/service/pipeline.hpp"
#include "snbv/service/service.hpp"
#include "snbv/testing/notify_socket.hpp"
#include "snbv/testing/slow_build.hpp"

namespace snbv {
namespace {

using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

// Sanitizer builds: budgets, the watchdog interval and waits scaled (a slower machine).
constexpr double kScale = testing::slowdown(4.0, 2.0);

/// The shipped SIL onboard config with S-NBV's planner file, as snbv_onboard loads them.
auto shippedConfig() {
  return loadOnboardConfig(std::string(SNBV_SOURCE_DIR) + "/config/sil_onboard.yaml",
                           std::string(SNBV_SOURCE_DIR) + "/config/planner/snbv.yaml");
}

/// For a child snbv_onboard: its state in `state_dir`, snapshots loaded and saved or not,
/// the planning budget and the stall and autopilot timeouts scaled for the build.
void forChild(OnboardConfig& cfg, const std::string& state_dir, bool snapshots) {
  cfg.service.state_dir = state_dir;
  cfg.service.load_snapshot = snapshots;
  cfg.service.save_snapshot = snapshots;
  cfg.service.threads.planning.budget_s *= kScale;
  cfg.service.stall_timeout_s *= kScale;
  cfg.link.autopilot_timeout_s *= kScale;
}

/// A map snapshot of a few frames seen from the scene's start, so that the service starts
/// mid-mission with something to plan on.
std::size_t makeSnapshot(const OnboardConfig& cfg, const std::string& scene_name, const std::string& path) {
  auto scene = sim::loadScene(sim::scenePath(std::string(SNBV_SOURCE_DIR) + "/config/scenes", scene_name));
  if (!scene) return 0;
  sim::SimCameraConfig cc;
  cc.geometry = cfg.perception.camera;
  auto camera = sim::SimCamera::create(scene.value(), cc);
  if (!camera) return 0;
  sim::SimFrame frame = camera.value()->makeFrame();
  SteadyClock clock;
  auto targets = std::vector<ClassId>{*classId("person")};
  auto pipeline = OnboardPipeline::create(cfg, targets, clock);
  if (!pipeline) return 0;
  const sim::Scene& s = scene.value();
  for (int i = 0; i < 8; ++i) {
    const double yaw = s.start_yaw_rad + 0.8 * i;
    const Eigen::Isometry3d T_W_B =
        Eigen::Translation3d(s.start_p_W) * Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ());
    const Eigen::Isometry3d T_W_C = T_W_B * sim::cameraMount(Eigen::Vector3d(0.1, 0.0, 0.0), 0.0);
    frame.frame_index = static_cast<std::uint64_t>(i);
    if (!camera.value()->render(T_W_C, clock.now(), frame).isOk()) return 0;
    (void)pipeline.value()->ingest(frame.depth, frame.masks);
  }
  if (!pipeline.value()->saveMap(path.c_str()).isOk()) return 0;
  return pipeline.value()->map().stats().blocks_in_use;
}

// snbv_onboard as systemd runs it: NOTIFY_SOCKET, WATCHDOG_USEC (watchdog_s) and
// WATCHDOG_PID set, stdout and stderr into `log_file`. The child's pid (-1: fork failed).
pid_t startOnboard(const std::string& config_file, const std::string& notify_socket,
                   const std::string& log_file, double watchdog_s) {
  const pid_t child = ::fork();
  if (child == 0) {
    ::setenv("NOTIFY_SOCKET", notify_socket.c_str(), 1);
    // WatchdogSec=1s (× kScale): WATCHDOG=1 every 0.5 s.
    ::setenv("WATCHDOG_USEC", std::to_string(static_cast<long>(watchdog_s * 1e6)).c_str(), 1);
    ::setenv("WATCHDOG_PID", std::to_string(::getpid()).c_str(), 1);
    FILE* out = std::freopen(log_file.c_str(), "w", stderr);
    if (out != nullptr) ::dup2(::fileno(stderr), 1);
    ::execl(SNBV_ONBOARD_EXE, SNBV_ONBOARD_EXE, "--config", config_file.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  return child;
}

// SIGTERM, then up to the unit's TimeoutStopSec (10 s; scaled like the planning budget in
// sanitizer builds, since stopping waits for a plan in progress: TSan, loaded machine:
// 10.3 s) for it to exit; SIGKILL after. True with its wait status when it exited by itself.
bool stopOnboard(pid_t child, testing::NotifySocket& manager, int& wstatus) {
  if (::kill(child, SIGTERM) != 0) return false;
  const auto sent = Clock::now();
  const auto stop_timeout = std::chrono::duration_cast<Clock::duration>(10s * kScale);
  pid_t done = 0;
  while (Clock::now() < sent + stop_timeout && (done = ::waitpid(child, &wstatus, WNOHANG)) == 0)
    manager.poll();
  if (done == 0) {
    ::kill(child, SIGKILL);
    ::waitpid(child, &wstatus, 0);
  }
  return done != 0;
}

TEST(SnbvOnboardProcess, NotifiesReadyStatusWatchdogAndStopsCleanlyOnSigterm) {
  snbv::testing::TempDir dir;
  ASSERT_FALSE(dir.path().empty());
  auto loaded = shippedConfig();
  ASSERT_TRUE(loaded);
  OnboardConfig cfg = std::move(loaded).value();
  std::string error;
  auto world = snbv::testing::SilWorld::create({"collapsed_room", 0.0, 200.0, dir.path()}, cfg, error);
  ASSERT_TRUE(world) << error;
  cfg.link.emulated_bus = world->hubPath();
  forChild(cfg, dir.path() + "/state", true);
  const double watchdog_s = 1.0 * kScale;
  ASSERT_EQ(::mkdir(cfg.service.state_dir.c_str(), 0700), 0);
  const std::string snapshot = snapshotPath(cfg.service);
  const std::size_t seeded_blocks = makeSnapshot(cfg, "collapsed_room", snapshot);
  ASSERT_GT(seeded_blocks, 0u);
  const std::string config_file = dir.path() + "/onboard.yaml";
  std::ofstream(config_file) << config::dumpYaml(onboardSchema(), &cfg);
  ASSERT_TRUE(world->start(nullptr));

  testing::NotifySocket manager(dir.path() + "/notify");
  ASSERT_TRUE(manager.bound());
  const std::string log_file = dir.path() + "/onboard.log";
  const pid_t child = startOnboard(config_file, manager.path(), log_file, watchdog_s);
  ASSERT_GE(child, 0);
  const auto dump_log = [&] {
    std::ifstream f(log_file);
    return std::string(std::istreambuf_iterator<char>(f), {});
  };

  // Mid-mission: READY (link up), then a STATUS that says it flies (not holding), then a
  // few watchdog periods.
  bool flying = false;
  const auto deadline = Clock::now() + 25s * kScale;
  // Under a sanitizer the planner rarely finishes within its budget: READY (link up,
  // planning running) is mid-mission enough there.
  while (Clock::now() < deadline && !flying && !(kScale > 1.0 && manager.has("READY=1"))) {
    manager.poll();
    for (const auto& m : manager.lines) {
      flying =
          flying || (m.second.rfind("STATUS=", 0) == 0 && m.second.find("link up") != std::string::npos &&
                     m.second.find("holding") == std::string::npos);
    }
  }
  const auto settle = Clock::now() + 2500ms * kScale;
  while (Clock::now() < settle) manager.poll();
  EXPECT_TRUE(manager.has("READY=1")) << dump_log();
  if (kScale == 1.0) {
    EXPECT_TRUE(flying) << dump_log();
  }

  const auto sent = Clock::now();
  int wstatus = 0;
  const bool done = stopOnboard(child, manager, wstatus);
  const double stop_s = std::chrono::duration<double>(Clock::now() - sent).count();
  for (int i = 0; i < 5; ++i) manager.poll();
  world->stop();
  std::printf("snbv_onboard stopped %.2f s after SIGTERM\n", stop_s);
  ASSERT_TRUE(done) << "did not exit within the unit's TimeoutStopSec (10 s, x" << kScale << " here)\n"
                    << dump_log();
  ASSERT_TRUE(WIFEXITED(wstatus)) << dump_log();
  EXPECT_EQ(WEXITSTATUS(wstatus), 0) << dump_log();
  EXPECT_TRUE(manager.has("STOPPING=1")) << dump_log();

  // STATUS names mode and target.
  bool status_ok = false;
  for (const auto& m : manager.lines) {
    status_ok = status_ok || m.second.rfind("STATUS=mode search, target person (1/1), link up", 0) == 0;
  }
  EXPECT_TRUE(status_ok);
  // WATCHDOG=1 at half of WATCHDOG_USEC, never late enough to trip it.
  std::vector<double> dogs;
  for (const auto& m : manager.lines) {
    if (m.second == "WATCHDOG=1") dogs.push_back(m.first);
  }
  ASSERT_GE(dogs.size(), 4u);
  std::vector<double> gaps;
  for (std::size_t i = 1; i < dogs.size(); ++i) gaps.push_back(dogs[i] - dogs[i - 1]);
  std::sort(gaps.begin(), gaps.end());
  const double median = gaps[gaps.size() / 2];
  std::printf("WATCHDOG=1: %zu messages, median gap %.3f s, max %.3f s\n", dogs.size(), median, gaps.back());
  // Half the interval, rounded up to the telemetry thread's period (it feeds the watchdog).
  EXPECT_GE(median, 0.45 * watchdog_s);
  EXPECT_LE(median, 0.5 * watchdog_s + cfg.service.threads.telemetry.period_s + 0.05);
  // Never late enough to trip it: a margin of a tenth of the interval in the plain build;
  // under the sanitizers (ThreadSanitizer runs this process several times slower, and one
  // gap of 3.77 s against a 4 s interval was seen) only below the interval itself.
  EXPECT_LT(gaps.back(), (kScale > 1.0 ? 1.0 : 0.9) * watchdog_s);

  // The snapshot was replaced atomically and loads.
  auto map = mapping::SemanticTsdfMap::create(cfg.mapping);
  ASSERT_TRUE(map);
  EXPECT_TRUE(mapping::loadSnapshot(snapshot.c_str(), *map.value()).isOk());
  EXPECT_GE(map.value()->stats().blocks_in_use, seeded_blocks);
  const std::string log = dump_log();
  EXPECT_NE(log.find("map snapshot saved"), std::string::npos) << log;
  std::printf("snbv_onboard's log:\n%s", log.c_str());
}

// SIGQUIT or SIGABRT (a stuck thread's abort(), systemd's watchdog timeout: WatchdogSec=
// in systemd.service(5) terminates with SIGABRT) while the control thread is alive: the
// process still dies of the signal, but the control thread commands a hold first (the
// handler waits for its acknowledgement; README "Reliability").
TEST(SnbvOnboardProcess, FatalSignalCommandsAHoldBeforeTheProcessDies) {
  const rlimit no_core{0, 0};
  ASSERT_EQ(::setrlimit(RLIMIT_CORE, &no_core), 0);  // inherited: no core files from the child
  for (const int signo : {SIGQUIT, SIGABRT}) {
    SCOPED_TRACE(signo == SIGQUIT ? "SIGQUIT" : "SIGABRT");
    snbv::testing::TempDir dir;
    auto loaded = shippedConfig();
    ASSERT_TRUE(loaded);
    OnboardConfig cfg = std::move(loaded).value();
    std::string error;
    auto world = snbv::testing::SilWorld::create({"collapsed_room", 0.0, 200.0, dir.path()}, cfg, error);
    ASSERT_TRUE(world) << error;
    cfg.link.emulated_bus = world->hubPath();
    forChild(cfg, dir.path() + "/state", false);
    const std::string config_file = dir.path() + "/onboard.yaml";
    std::ofstream(config_file) << config::dumpYaml(onboardSchema(), &cfg);
    ASSERT_TRUE(world->start(nullptr));
    testing::NotifySocket manager(dir.path() + "/notify");
    ASSERT_TRUE(manager.bound());
    const std::string log_file = dir.path() + "/onboard.log";
    const pid_t child = startOnboard(config_file, manager.path(), log_file, 2.0 * kScale);
    ASSERT_GE(child, 0);
    // Link up (READY), a vehicle state known, setpoints streaming.
    const auto deadline = Clock::now() + 25s * kScale;
    while (Clock::now() < deadline && !manager.has("READY=1")) manager.poll();
    const std::uint64_t before = world->autopilotSetpoints();
    const auto settle = Clock::now() + 1500ms * kScale;
    while (Clock::now() < settle) manager.poll();
    EXPECT_GT(world->autopilotSetpoints(), before) << "setpoints stream before the signal";

    ASSERT_EQ(::kill(child, signo), 0);
    int wstatus = 0;
    pid_t done = 0;
    const auto until = Clock::now() + 10s * kScale;
    while (Clock::now() < until && (done = ::waitpid(child, &wstatus, WNOHANG)) == 0) manager.poll();
    if (done == 0) {
      ::kill(child, SIGKILL);
      ::waitpid(child, &wstatus, 0);
    }
    world->stop();
    std::ifstream f(log_file);
    const std::string log(std::istreambuf_iterator<char>(f), {});
    ASSERT_NE(done, 0) << "did not die of the signal within 10 s\n" << log;
    // Still a crash to the service manager (failed unit, core dump where enabled).
    ASSERT_TRUE(WIFSIGNALED(wstatus)) << log;
    EXPECT_EQ(WTERMSIG(wstatus), signo) << log;
    EXPECT_NE(log.find("commanding a hold before exiting"), std::string::npos) << log;
    EXPECT_NE(log.find("hold sent by the control thread"), std::string::npos) << log;
  }
}

// The service binary over MAVLink/UDP with the PX4 profile (link.transport: udp, bind on a
// loopback port; the SIL world's emulated PX4 sends to it from a port of its own, which the
// service learns): it reaches OFFBOARD (the PX4 entry rule needs its setpoint stream for a
// second first) and flies, then stops cleanly.
TEST(SnbvOnboardProcess, FliesPx4OffboardOverUdp) {
  snbv::testing::TempDir dir;
  ASSERT_FALSE(dir.path().empty());
  auto loaded = shippedConfig();
  ASSERT_TRUE(loaded);
  OnboardConfig cfg = std::move(loaded).value();
  // A free loopback port for the service (found by binding port 0, then given to it).
  UdpOptions probe_options;
  probe_options.bind = "127.0.0.1:0";
  auto probe = std::make_unique<UdpTransport>(probe_options);
  ASSERT_TRUE(probe->open().isOk());
  const std::string service_port = std::to_string(probe->localPort());
  probe.reset();
  UdpOptions ap_options;
  ap_options.bind = "127.0.0.1:0";
  ap_options.remote = "127.0.0.1:" + service_port;
  UdpTransport autopilot_udp(ap_options);
  ASSERT_TRUE(autopilot_udp.open().isOk());
  snbv::testing::SilWorldOptions wo{"collapsed_room", 0.0, 200.0, dir.path()};
  wo.autopilot_stream = &autopilot_udp;
  wo.px4 = true;
  std::string error;
  auto world = snbv::testing::SilWorld::create(wo, cfg, error);
  ASSERT_TRUE(world) << error;
  cfg.link.transport = LinkTransportKind::kUdp;
  cfg.link.autopilot = AutopilotKind::kPx4;
  cfg.link.udp.bind = "127.0.0.1:" + service_port;
  forChild(cfg, dir.path(), false);
  const std::string config_file = dir.path() + "/onboard.yaml";
  std::ofstream(config_file) << config::dumpYaml(onboardSchema(), &cfg);
  ASSERT_TRUE(world->start(nullptr));
  testing::NotifySocket manager(dir.path() + "/notify");
  ASSERT_TRUE(manager.bound());
  const std::string log_file = dir.path() + "/onboard.log";
  const pid_t child = startOnboard(config_file, manager.path(), log_file, 1.0 * kScale);
  ASSERT_GE(child, 0);
  const auto dump_log = [&] {
    std::ifstream f(log_file);
    return std::string(std::istreambuf_iterator<char>(f), {});
  };
  bool up = false;
  const auto deadline = Clock::now() + 20s * kScale;
  while (Clock::now() < deadline && !up) {
    manager.poll();
    for (const auto& m : manager.lines) {
      up = up || (m.second.rfind("STATUS=", 0) == 0 && m.second.find("link up") != std::string::npos);
    }
  }
  const auto settle = Clock::now() + 1s;
  while (Clock::now() < settle) manager.poll();
  const std::uint64_t flown = world->autopilotSetpoints();  // acted on in OFFBOARD only
  int wstatus = 0;
  const bool exited = stopOnboard(child, manager, wstatus);
  world->stop();
  EXPECT_TRUE(up) << dump_log();
  EXPECT_GT(flown, 10u) << dump_log();
  ASSERT_TRUE(exited) << dump_log();
  ASSERT_TRUE(WIFEXITED(wstatus)) << dump_log();
  EXPECT_EQ(WEXITSTATUS(wstatus), 0) << dump_log();
  const std::string log = dump_log();
  EXPECT_NE(log.find("autopilot link: px4 over udp"), std::string::npos) << log;
}

}  // namespace
}  // namespace snbv
