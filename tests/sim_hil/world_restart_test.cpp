// The SIL world process restarted mid-mission (issue 16, "links recover"): `snbv_sil world`
// and the unchanged `snbv_onboard` as child processes, DDS on loopback and the emulated
// CAN bus between them. The first world is killed (SIGKILL, as a crash) while the onboard
// side flies; a second world starts on the same bus path. The onboard side must see the
// link go down, re-join the new hub (counted), bring the link up again and stream
// setpoints that the new world's autopilot accepts, then stop cleanly on SIGTERM.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "loopback_env.hpp"
#include "snbv/config/loader.hpp"
#include "snbv/onboard_config/onboard_config.hpp"
#include "snbv/service/config_schema.hpp"
#include "snbv/testing/notify_socket.hpp"
#include "snbv/testing/slow_build.hpp"

namespace snbv {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;
using SteadyTime = std::chrono::steady_clock;

// Sanitizer builds run the onboard side several times slower: waits scaled.
constexpr double kScale = testing::slowdown(4.0, 2.0);

using testing::NotifySocket;
using testing::readFile;

bool linkUp(const std::string& status) {
  return status.find("link up") != std::string::npos;
}

/// A child process with stdout and stderr in `log`.
pid_t spawn(const std::vector<std::string>& args, const std::string& log, const std::string& notify = "") {
  const pid_t child = ::fork();
  if (child == 0) {
    if (!notify.empty()) ::setenv("NOTIFY_SOCKET", notify.c_str(), 1);
    FILE* out = std::freopen(log.c_str(), "w", stderr);
    if (out != nullptr) ::dup2(::fileno(stderr), 1);
    std::vector<char*> argv;
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  return child;
}

/// Waits up to `timeout` for `pid`; its exit status, 128 + signal, or -1 when still running.
/// Keeps reading `notify` meanwhile: a service manager that stops reading fills the
/// socket's queue, and the onboard side's sd_notify() then blocks its telemetry thread.
int waitExit(pid_t pid, std::chrono::duration<double> timeout, NotifySocket* notify = nullptr) {
  const auto until = SteadyTime::now() + timeout;
  int status = 0;
  while (SteadyTime::now() < until) {
    if (::waitpid(pid, &status, WNOHANG) == pid)
      return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    if (notify != nullptr) {
      notify->poll();
    } else {
      std::this_thread::sleep_for(20ms);
    }
  }
  return -1;
}

/// "... autopilot: N setpoints accepted ..." from a world's output; -1 if absent.
long long setpointsAccepted(const std::string& out) {
  const std::string key = " setpoints accepted";
  const auto at = out.rfind(key);
  if (at == std::string::npos) return -1;
  auto start = out.rfind(' ', at - 1);
  return std::atoll(out.substr(start + 1, at - start - 1).c_str());
}

/// "... NAME N ..." after `prefix` in `log`: the number after the words `label`; -1 if absent.
long long countAfter(const std::string& log, const std::string& label) {
  const auto at = log.rfind(label);
  if (at == std::string::npos) return -1;
  return std::atoll(log.c_str() + at + label.size());
}

struct Layout {
  fs::path root;
  fs::path mission;
  fs::path onboard;
  fs::path bus;
};

TEST(SilWorldRestart, OnboardRejoinsTheRestartedWorldAndFliesOn) {
  const dds::DdsConfig dc = dds::testing::loopbackConfig();  // also sets CYCLONEDDS_URI for the children
  Layout l;
  l.root = fs::temp_directory_path() / ("snbv_world_restart_" + std::to_string(::getpid()));
  fs::remove_all(l.root);
  fs::create_directories(l.root / "missions");
  fs::create_directories(l.root / "state");
  fs::create_symlink(fs::path(SNBV_SOURCE_DIR) / "config" / "scenes", l.root / "scenes");
  l.bus = l.root / "bus";
  // The world reads the mission's onboard file for the bus path and camera; the onboard
  // side reads the same file (with its planner file), DDS domain and state of its own.
  auto loaded = loadOnboardConfig(std::string(SNBV_SOURCE_DIR) + "/config/sil_onboard.yaml",
                                  std::string(SNBV_SOURCE_DIR) + "/config/planner/snbv.yaml");
  ASSERT_TRUE(loaded) << loaded.error().message();
  OnboardConfig cfg = std::move(loaded).value();
  cfg.link.emulated_bus = l.bus.string();
  cfg.service.state_dir = (l.root / "state").string();
  cfg.service.load_snapshot = false;
  cfg.service.save_snapshot = false;
  cfg.dds.domain_id = dc.domain_id;
  cfg.dds.topic_prefix = dc.topic_prefix;
  cfg.service.threads.planning.budget_s *= kScale;
  cfg.service.stall_timeout_s *= kScale;
  l.onboard = l.root / "onboard.yaml";
  std::ofstream(l.onboard) << config::dumpYaml(onboardSchema(), &cfg);
  std::string m = readFile(fs::path(SNBV_SOURCE_DIR) / "config" / "missions" / "collapsed_room.yaml");
  const auto oc = m.find("onboard_config:");
  m.replace(oc, m.find('\n', oc) - oc, "onboard_config: ../onboard.yaml");
  l.mission = l.root / "missions" / "collapsed_room.yaml";
  std::ofstream(l.mission) << m;

  const auto world = [&](const char* duration_s, const std::string& name) {
    return spawn({SNBV_SIL_EXE, "world", "--mission", l.mission.string(), "--duration", duration_s,
                  "--dds-domain", std::to_string(dc.domain_id), "--topic-prefix", dc.topic_prefix,
                  "--wait-onboard", "60", "--out", (l.root / name).string()},
                 (l.root / (name + ".log")).string());
  };
  const auto waitForHub = [&] {
    for (int i = 0; i < 600 && !fs::exists(l.bus); ++i) std::this_thread::sleep_for(50ms);
    return fs::exists(l.bus);
  };

  pid_t first = world("600", "world1");
  ASSERT_GT(first, 0);
  ASSERT_TRUE(waitForHub()) << readFile(l.root / "world1.log");
  NotifySocket notify((l.root / "notify").string(), 20ms);
  ASSERT_TRUE(notify.bound());
  const std::string onboard_log = (l.root / "onboard.log").string();
  pid_t onboard = spawn({SNBV_ONBOARD_EXE, "--config", l.onboard.string()}, onboard_log, notify.path());
  ASSERT_GT(onboard, 0);
  const auto cleanup = [&] {
    for (pid_t p : {onboard, first}) {
      if (p > 0) {
        ::kill(p, SIGKILL);
        ::waitpid(p, nullptr, 0);
      }
    }
  };

  // Mid-mission: link up and a few seconds of flight.
  const bool up = notify.waitStatus(linkUp, 60s * kScale);
  if (!up) cleanup();
  ASSERT_TRUE(up) << readFile(onboard_log);
  (void)notify.waitStatus([](const std::string&) { return false; }, 3s);  // flying a while

  // The world dies; its socket file stays behind, as after a crash.
  ASSERT_EQ(::kill(first, SIGKILL), 0);
  ASSERT_EQ(waitExit(first, 10s, &notify), 128 + SIGKILL);
  first = -1;
  const bool down = notify.waitStatus([](const std::string& s) { return !linkUp(s); }, 20s * kScale);
  if (!down) cleanup();
  ASSERT_TRUE(down) << "the onboard side never saw the link go\n" << readFile(onboard_log);

  // A new world on the same bus path: the link comes back and the mission goes on there.
  const pid_t second = world("20", "world2");
  ASSERT_GT(second, 0);
  const bool back = notify.waitStatus(linkUp, 60s * kScale);
  const int world_status = waitExit(second, 120s * kScale, &notify);
  if (world_status < 0) ::kill(second, SIGKILL), ::waitpid(second, nullptr, 0);
  ::kill(onboard, SIGTERM);
  const int onboard_status = waitExit(onboard, 20s * kScale, &notify);
  if (onboard_status < 0) cleanup();
  onboard = -1;
  const std::string log = readFile(onboard_log);
  const std::string world2 = readFile(l.root / "world2.log");
  std::printf("second world's output:\n%s\nonboard log:\n%s", world2.c_str(), log.c_str());

  EXPECT_TRUE(back) << "the link never came back after the world restarted";
  EXPECT_TRUE(world_status == 0 || world_status == 5)
      << "second world exit " << world_status;  // 5: targets not found in 20 s
  EXPECT_GT(setpointsAccepted(world2), 0) << "the second world's autopilot accepted no setpoint";
  EXPECT_EQ(onboard_status, 0);
  EXPECT_GE(countAfter(log, "bus re-joined "), 1) << "the port's re-join is counted";
  EXPECT_GE(countAfter(log, ", recovered "), 1) << "the link's recovery is counted";
  fs::remove_all(l.root);
}

}  // namespace
}  // namespace snbv
