// snbv_onboard as a process, against what a vehicle meets (issue 16): every accepted
// config runs (and stays below its memory ceiling), a second instance on the same state
// directory or node is refused without harming the first, SIGHUP stops it like SIGTERM,
// a refused snapshot is moved aside and a killed save's temp file is swept. The bus is an
// emulated CAN hub in this process; no autopilot answers (the service runs, link down).
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include "snbv/common/clock.hpp"
#include "snbv/config/loader.hpp"
#include "snbv/firmware_bridge/emulated_bus.hpp"
#include "snbv/mapping/snapshot.hpp"
#include "snbv/onboard_config/onboard_config.hpp"
#include "snbv/planning/config_schema.hpp"
#include "snbv/service/budget.hpp"
#include "snbv/service/config_schema.hpp"
#include "snbv/service/service.hpp"
#include "snbv/service/state_dir.hpp"
#include "temp_dir.hpp"

namespace snbv {
namespace {

using namespace std::chrono_literals;
namespace fs = std::filesystem;

#if defined(__SANITIZE_THREAD__) || defined(__SANITIZE_ADDRESS__)
constexpr bool kSanitized = true;
#else
constexpr bool kSanitized = false;
#endif

const std::string kSource = SNBV_SOURCE_DIR;

std::string readAll(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(f), {});
}

/// One snbv_onboard child; stdout and stderr into `log`.
struct Child {
  pid_t pid = -1;
  std::string log;

  static Child start(const std::vector<std::string>& args, const std::string& log) {
    Child c;
    c.log = log;
    c.pid = ::fork();
    if (c.pid == 0) {
      FILE* out = std::freopen(log.c_str(), "w", stderr);
      if (out != nullptr) ::dup2(::fileno(stderr), 1);
      std::vector<char*> argv{const_cast<char*>(SNBV_ONBOARD_EXE)};
      for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
      argv.push_back(nullptr);
      ::execv(SNBV_ONBOARD_EXE, argv.data());
      ::_exit(127);
    }
    return c;
  }
  [[nodiscard]] bool alive() const { return ::waitpid(pid, nullptr, WNOHANG) == 0; }
  /// Waits up to `timeout`; the exit status, 128 + signal when killed, -1 when still running.
  int wait(std::chrono::milliseconds timeout) {
    const auto until = std::chrono::steady_clock::now() + timeout;
    int status = 0;
    while (std::chrono::steady_clock::now() < until) {
      const pid_t r = ::waitpid(pid, &status, WNOHANG);
      if (r == pid) {
        pid = -1;
        return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
      }
      std::this_thread::sleep_for(20ms);
    }
    return -1;
  }
  /// Peak resident memory of the running child [MiB] (VmHWM), 0 when unknown.
  [[nodiscard]] double peakRssMib() const {
    std::ifstream f("/proc/" + std::to_string(pid) + "/status");
    std::string line;
    while (std::getline(f, line)) {
      if (line.rfind("VmHWM:", 0) == 0) return std::stod(line.substr(6)) / 1024.0;  // kB
    }
    return 0.0;
  }
  ~Child() {
    if (pid > 0) {
      ::kill(pid, SIGKILL);
      ::waitpid(pid, nullptr, 0);
    }
  }
  [[nodiscard]] std::string output() const { return readAll(log); }
};

/// A temp directory with a running emulated CAN hub in it.
class Bench : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(dir.ok());
    hub = std::make_unique<EmulatedBusHub>(dir.file("canbus"));
    ASSERT_TRUE(hub->open().isOk());
    ASSERT_TRUE(hub->start().isOk());
  }
  void TearDown() override { hub->stop(); }

  /// `base` (the built-in defaults when null) on the hub, with state in `state`.
  std::string writeConfig(const std::string& name, const std::string& state, OnboardConfig c = {}) {
    c.link.transport = LinkTransportKind::kEmulated;
    c.link.emulated_bus = hub->path();
    c.service.state_dir = state;
    c.service.load_snapshot = true;
    c.service.save_snapshot = true;
    c.dds.enabled = false;
    const std::string path = dir.file(name);
    std::ofstream(path) << config::dumpYaml(onboardSchema(), &c);
    return path;
  }

  testing::TempDir dir;
  std::unique_ptr<EmulatedBusHub> hub;
};

/// Runs `args` for `run_for`, then SIGTERM; the exit status. `peak_mib`: its VmHWM.
int runThenTerminate(const std::vector<std::string>& args, const std::string& log,
                     std::chrono::milliseconds run_for, double* peak_mib, std::string* output) {
  Child c = Child::start(args, log);
  const int early = c.wait(run_for);
  if (early >= 0) {
    *output = c.output();
    return early;
  }
  if (peak_mib != nullptr) *peak_mib = c.peakRssMib();
  ::kill(c.pid, SIGTERM);
  const int status = c.wait(15s);
  *output = c.output();
  return status;
}

// Every config file in config/ and tests/data/ that --check accepts runs for a few
// seconds and stops cleanly (exit 0, no abort), and stays below the lowest ceiling
// --check accepts for it (its own memory budget): the budget is an upper bound.
TEST_F(Bench, EveryAcceptedConfigRunsBelowItsMemoryBudget) {
  std::vector<std::pair<std::string, std::string>> runs;  // (onboard file, planner file)
  std::vector<std::string> planners;
  for (const auto& root : {kSource + "/config", kSource + "/tests/data"}) {
    for (const auto& e : fs::recursive_directory_iterator(root)) {
      if (e.path().extension() != ".yaml") continue;
      OnboardConfig c;
      if (config::loadFileInto(e.path().string(), onboardSchema(), &c))
        runs.emplace_back(e.path().string(), "");
      PlanningConfig p;
      if (config::loadFileInto(e.path().string(), planningSchema(), &p))
        planners.push_back(e.path().string());
    }
  }
  for (const auto& p : planners) runs.emplace_back(kSource + "/config/sil_onboard.yaml", p);
  ASSERT_GE(runs.size(), 5u);  // onboard.yaml, sil_onboard.yaml, three planner files
  int n = 0;
  for (const auto& [onboard, planner] : runs) {
    SCOPED_TRACE(onboard + (planner.empty() ? "" : " + " + planner));
    auto loaded = loadOnboardConfig(onboard, planner);
    ASSERT_TRUE(loaded) << loaded.error().message();
    OnboardConfig c = std::move(loaded).value();
    // The lowest ceiling it accepts: its own budget, rounded up to a MiB.
    c.service.memory_max_mib = static_cast<int>(std::ceil(memoryBudget(c).total_bytes / (1024.0 * 1024.0)));
    const std::string file =
        writeConfig("run" + std::to_string(n) + ".yaml", dir.file("state" + std::to_string(n)), c);
    std::vector<std::string> args{"--config", file};
    if (!planner.empty()) args.insert(args.end(), {"--planner", planner});
    std::string out;
    ASSERT_EQ(runThenTerminate({"--check", "--config", file}, dir.file("check.log"), 10s, nullptr, &out), 0)
        << out;
    double peak_mib = 0.0;
    const int status = runThenTerminate(args, dir.file("run.log"), 3s, &peak_mib, &out);
    EXPECT_EQ(status, 0) << out;
    std::printf("%s%s: peak RSS %.0f MiB, budget %d MiB\n", fs::path(onboard).filename().c_str(),
                planner.empty() ? "" : (" + " + fs::path(planner).filename().string()).c_str(), peak_mib,
                c.service.memory_max_mib);
    if (!kSanitized) {
      EXPECT_GT(peak_mib, 0.0);
      EXPECT_LE(peak_mib, c.service.memory_max_mib);
    }
    ++n;
  }
}

TEST_F(Bench, SighupHoldsSavesTheMapAndExitsZero) {
  const std::string state = dir.file("state");
  const std::string cfg = writeConfig("onboard.yaml", state);
  Child c = Child::start({"--config", cfg}, dir.file("onboard.log"));
  ASSERT_EQ(c.wait(2s), -1) << c.output();
  ASSERT_EQ(::kill(c.pid, SIGHUP), 0);
  EXPECT_EQ(c.wait(15s), 0) << c.output();  // was 129: killed by the signal, no snapshot
  EXPECT_NE(c.output().find("SIGHUP: holding, stopping planning, saving the map"), std::string::npos)
      << c.output();
  EXPECT_TRUE(fs::exists(state + "/map.snbvmap")) << c.output();
}

TEST_F(Bench, SecondInstanceIsRefusedAndTheFirstKeepsWhatItOwns) {
  const std::string state = dir.file("state");
  const std::string cfg = writeConfig("onboard.yaml", state);
  Child first = Child::start({"--config", cfg}, dir.file("first.log"));
  ASSERT_EQ(first.wait(2s), -1) << first.output();
  const std::string port = hub->path() + "-node42";
  ASSERT_TRUE(fs::exists(port));

  // The same state directory: refused before it touches the bus.
  Child second = Child::start({"--config", cfg}, dir.file("second.log"));
  EXPECT_EQ(second.wait(10s), 5) << second.output();
  EXPECT_NE(second.output().find("is locked by another snbv_onboard"), std::string::npos) << second.output();
  // Another state directory but the same node id: the bus port is taken, refused.
  const std::string other = writeConfig("other.yaml", dir.file("state2"));
  Child third = Child::start({"--config", other}, dir.file("third.log"));
  EXPECT_EQ(third.wait(10s), 3) << third.output();
  EXPECT_NE(third.output().find("in use by a live port"), std::string::npos) << third.output();

  // The first still runs on its own socket and saves its own snapshot.
  EXPECT_TRUE(first.alive());
  EXPECT_TRUE(fs::exists(port));
  EXPECT_EQ(hub->peerCount(), 1u);
  ASSERT_EQ(::kill(first.pid, SIGTERM), 0);
  EXPECT_EQ(first.wait(15s), 0) << first.output();
  EXPECT_TRUE(fs::exists(state + "/map.snbvmap"));
  EXPECT_FALSE(fs::exists(port));  // its own socket, removed by its owner
}

TEST_F(Bench, RefusedSnapshotIsMovedAsideAndStaleTempFilesAreSwept) {
  const std::string state = dir.file("state");
  ASSERT_EQ(::mkdir(state.c_str(), 0700), 0);
  const std::string bad = "SNBVMAP\0 not a map at all";
  std::ofstream(state + "/map.snbvmap", std::ios::binary) << bad;
  std::ofstream(state + "/map.snbvmap.tmp.99999") << "half a save";  // kill -9 during a save
  const std::string cfg = writeConfig("onboard.yaml", state);
  Child c = Child::start({"--config", cfg}, dir.file("onboard.log"));
  ASSERT_EQ(c.wait(2s), -1) << c.output();
  ::kill(c.pid, SIGTERM);
  EXPECT_EQ(c.wait(15s), 0) << c.output();
  EXPECT_FALSE(fs::exists(state + "/map.snbvmap.tmp.99999"));
  std::vector<fs::path> aside;
  for (const auto& e : fs::directory_iterator(state)) {
    if (e.path().filename().string().rfind("map.snbvmap.rejected-", 0) == 0) aside.push_back(e.path());
  }
  ASSERT_EQ(aside.size(), 1u) << c.output();
  EXPECT_EQ(readAll(aside[0].string()), bad);  // kept as it was
  EXPECT_NE(c.output().find("moved aside to " + aside[0].string()), std::string::npos) << c.output();
  // The new snapshot beside it is this run's map.
  OnboardConfig defaults;
  auto map = mapping::SemanticTsdfMap::create(defaults.mapping);
  ASSERT_TRUE(map);
  EXPECT_TRUE(mapping::loadSnapshot((state + "/map.snbvmap").c_str(), *map.value()).isOk());
}

TEST_F(Bench, MissingStateDirectoryIsMadeAtStart) {
  const std::string state = dir.file("a/b/state");
  const std::string cfg = writeConfig("onboard.yaml", state);
  Child c = Child::start({"--config", cfg}, dir.file("onboard.log"));
  ASSERT_EQ(c.wait(2s), -1) << c.output();
  EXPECT_TRUE(fs::is_directory(state));
  ::kill(c.pid, SIGTERM);
  EXPECT_EQ(c.wait(15s), 0) << c.output();
  EXPECT_TRUE(fs::exists(state + "/map.snbvmap"));
}

TEST(StateDir, MovingAsideNeverOverwritesAnEarlierRejectedFile) {
  testing::TempDir dir;
  ASSERT_TRUE(dir.ok());
  const std::string path = dir.file("map.snbvmap");
  std::vector<std::string> moved;
  for (int i = 0; i < 3; ++i) {  // within one second: the same time stamp
    std::ofstream(path) << "refused " << i;
    moved.push_back(moveAside(path));
    ASSERT_FALSE(moved.back().empty()) << std::strerror(errno);
    EXPECT_FALSE(fs::exists(path));
  }
  EXPECT_NE(moved[0], moved[1]);
  EXPECT_NE(moved[1], moved[2]);
  for (int i = 0; i < 3; ++i)
    EXPECT_EQ(readAll(moved[static_cast<std::size_t>(i)]), "refused " + std::to_string(i));
}

TEST(StateDir, SecondLockOnTheSameDirectoryIsRefused) {
  testing::TempDir dir;
  ServiceConfig c;
  c.state_dir = dir.file("state");
  auto first = StateDir::open(c);
  ASSERT_TRUE(first) << first.error().message;
  auto second = StateDir::open(c);
  ASSERT_FALSE(second);
  EXPECT_TRUE(second.error().held_by_other);
  c.state_dir = "/dev/null/state";
  auto bad = StateDir::open(c);
  ASSERT_FALSE(bad);
  EXPECT_FALSE(bad.error().held_by_other);
}

}  // namespace
}  // namespace snbv
