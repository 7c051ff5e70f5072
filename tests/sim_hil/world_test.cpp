// The SIL world process alone (`snbv_sil world`): started as a child process, it must
// publish camera frames over DDS at the camera rate with the configured sizes, as a
// RealSense driver and a segmentation node would (the default camera topics, system-time
// stamps, no pose), and its emulated autopilot must answer a companion link on the
// emulated CAN bus with a pose stream that covers the frames' stamps once TIMESYNC has
// mapped its clock. No onboard service: the targets are not found (exit status 5) and
// the summary says so.

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "loopback_env.hpp"
#include "snbv/common/system_time.hpp"
#include "snbv/config/loader.hpp"
#include "snbv/dds/frames.hpp"
#include "snbv/dds/telemetry.hpp"
#include "snbv/firmware_bridge/autopilot_link.hpp"
#include "snbv/firmware_bridge/dronecan_node.hpp"
#include "snbv/firmware_bridge/emulated_bus.hpp"
#include "snbv/firmware_bridge/pose_history.hpp"
#include "snbv/mapping/mesh.hpp"
#include "snbv/onboard_config/onboard_config.hpp"
#include "snbv/service/config_schema.hpp"
#include "snbv/sim_hil/scene.hpp"
#include "snbv/testing/slow_build.hpp"

namespace snbv {
namespace {

namespace fs = std::filesystem;

using testing::readFile;

/// A mission folder layout of its own (missions/, scenes/ → the shipped scenes, the onboard
/// config with a bus path unique to this test) so parallel runs do not share a bus.
struct WorldLayout {
  fs::path root;
  fs::path mission;
  fs::path onboard;
  fs::path bus;
  /// `camera_domain`: the onboard config's dds.camera_input.domain_id (the world publishes
  /// its frames there, as a camera driver on the companion would).
  explicit WorldLayout(int camera_domain) {
    root = fs::temp_directory_path() / ("snbv_world_test_" + std::to_string(::getpid()));
    fs::remove_all(root);
    fs::create_directories(root / "missions");
    fs::create_symlink(fs::path(SNBV_SOURCE_DIR) / "config" / "scenes", root / "scenes");
    bus = root / "bus";
    std::string cfg = readFile(fs::path(SNBV_SOURCE_DIR) / "config" / "sil_onboard.yaml");
    const auto at = cfg.find("emulated_bus:");
    cfg.replace(at, cfg.find('\n', at) - at, "emulated_bus: " + bus.string());
    cfg += "\ndds:\n  camera_input:\n    domain_id: " + std::to_string(camera_domain) + "\n";
    onboard = root / "onboard.yaml";
    std::ofstream(onboard) << cfg;
    std::string m = readFile(fs::path(SNBV_SOURCE_DIR) / "config" / "missions" / "collapsed_room.yaml");
    const auto oc = m.find("onboard_config:");
    m.replace(oc, m.find('\n', oc) - oc, "onboard_config: ../onboard.yaml");
    mission = root / "missions" / "collapsed_room.yaml";
    std::ofstream(mission) << m;
  }
  ~WorldLayout() { fs::remove_all(root); }

  /// The world's results folder.
  [[nodiscard]] std::string out() const { return (root / "out").string(); }

  /// Starts `snbv_sil world` on this layout's mission for `duration_s` with DDS `dc` (and
  /// 20 s to wait for the onboard side). Returns the child's pid, −1 when fork failed.
  [[nodiscard]] pid_t startWorld(const dds::DdsConfig& dc, const char* duration_s) const {
    const std::string results = out();
    const pid_t child = ::fork();
    if (child == 0) {
      ::execl(SNBV_SIL_EXE, SNBV_SIL_EXE, "world", "--mission", mission.c_str(), "--duration", duration_s,
              "--dds-domain", std::to_string(dc.domain_id).c_str(), "--topic-prefix", dc.topic_prefix.c_str(),
              "--wait-onboard", "20", "--out", results.c_str(), static_cast<char*>(nullptr));
      ::_exit(127);
    }
    return child;
  }
};

/// Opens the companion's port on the world's bus, waiting (up to 15 s) for the world to set
/// up the hub. False if it never appeared.
[[nodiscard]] bool openWhenTheHubIsUp(EmulatedBusPort& port) {
  for (int i = 0; i < 300; ++i) {
    if (port.open().isOk()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return false;
}

TEST(SilWorldProcess, FramesOverDdsAndAutopilotOnTheBus) {
  dds::DdsConfig dc = dds::testing::loopbackConfig();  // also sets CYCLONEDDS_URI for the child
  WorldLayout layout(dc.camera_input.domain_id);
  const dds::DdsConfig defaults;
  dc.depth_topic = defaults.depth_topic;  // the world publishes on the RealSense-like defaults
  dc.camera_info_topic = defaults.camera_info_topic;
  dc.masks_topic = defaults.masks_topic;
  // This test asserts that no frame is rejected: the readers keep 3 s of frames, so that a
  // test process descheduled for a few hundred ms on a loaded machine loses none to its
  // own history (a depth image pushed out of a KEEP_LAST 2 history while its masks wait
  // is rejected as unmatched, once seen at load 6). What is tested is the world's stream.
  for (dds::TopicQos* q : {&dc.qos.depth_image, &dc.qos.camera_info, &dc.qos.masks}) q->history_depth = 16;
  auto onboard_cfg = config::loadFile(layout.onboard.string(), onboardSchema());
  ASSERT_TRUE(onboard_cfg) << onboard_cfg.error().message();
  const OnboardConfig& oc = onboard_cfg.value();

  // The onboard side's DDS reader first, so the world starts streaming at once; on the
  // local-only camera domain, as snbv_onboard's.
  auto participant = dds::Participant::createCameraInput(dc);
  ASSERT_TRUE(participant) << participant.error();
  struct Seen {
    double t_s;
    int w, h, rgb_w, rgb_h, masks;
    bool identity_pose;
    double stamp_s;
    double arrival_s;  ///< steady clock at delivery
  };
  std::vector<Seen> seen;
  SteadyClock clock;
  SystemTimeMap system_time(clock);
  const auto t_start = std::chrono::steady_clock::now();
  auto sub = dds::FrameSubscriber::create(
      *participant.value(),
      [&](const DepthImage& d, const InstanceMasks& m) {
        seen.push_back({std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count(),
                        d.intrinsics.width_px, d.intrinsics.height_px, m.intrinsics.width_px,
                        m.intrinsics.height_px, m.mask_count, d.T_W_C.isApprox(Eigen::Isometry3d::Identity()),
                        toSeconds(d.stamp), toSeconds(clock.now())});
      },
      &system_time);
  ASSERT_TRUE(sub);

  const std::string out = layout.out();
  const pid_t child = layout.startWorld(dc, "6");
  ASSERT_GE(child, 0);

  // The companion's link on the world's bus (the hub appears once the world is set up), its
  // pose samples into a history as the service keeps them.
  EmulatedBusPort port(clock, layout.bus.string(), layout.bus.string() + ".companion");
  const bool bus_open = openWhenTheHubIsUp(port);
  ASSERT_TRUE(bus_open) << "the world's CAN hub never appeared at " << layout.bus;
  AutopilotLink link(oc.link, port, clock);
  struct History final : PoseSampleSink {
    PoseHistory h{512, 0.25};
    void onPosition(TimePoint t, const Eigen::Vector3d& p) noexcept override { (void)h.addPosition(t, p); }
    void onAttitude(TimePoint t, const Eigen::Quaterniond& q) noexcept override { (void)h.addAttitude(t, q); }
  } history;
  link.setPoseSampleSink(&history);

  bool link_up = false;
  int status = -1;
  for (;;) {
    link.spinOnce();
    (void)sub.value()->poll();
    link_up = link_up || link.state() == LinkState::kUp;
    if (::waitpid(child, &status, WNOHANG) == child) break;
    if (std::chrono::steady_clock::now() - t_start > std::chrono::seconds(60)) {
      ::kill(child, SIGKILL);
      (void)::waitpid(child, &status, 0);
      FAIL() << "the world did not end within 60 s";
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  (void)sub.value()->poll();

  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 5) << "no onboard: the world ends with 'targets not found'";
  EXPECT_TRUE(link_up) << "the emulated autopilot never answered the companion link";
  ASSERT_TRUE(link.timeSync().synced()) << "no TIMESYNC answers from the emulated autopilot";

  // Frames: sizes from the onboard config and the camera, ~5 Hz for ~6 s, no pose on the
  // wire, stamps in system time that map to our steady clock just before their arrival;
  // the autopilot's pose stream (its clock 20 s off and drifting, mapped by TIMESYNC)
  // covers the frames' stamps once synced.
  ASSERT_GE(seen.size(), 10u) << "rejects: " << sub.value()->stats().rejects.total() << " ("
                              << sub.value()->lastRejectReason() << ")";
  std::vector<bool> posed;
  for (const auto& s : seen) {
    EXPECT_EQ(s.w, oc.perception.camera.depth_width_px);
    EXPECT_EQ(s.h, oc.perception.camera.depth_height_px);
    EXPECT_EQ(s.rgb_w, 640);
    EXPECT_EQ(s.rgb_h, 360);
    EXPECT_TRUE(s.identity_pose);
    EXPECT_GT(s.arrival_s - s.stamp_s, -0.01);  // not from the future (jitter ±2 ms)
    EXPECT_LT(s.arrival_s - s.stamp_s, 0.5);    // and fresh: the same clock on both ends
    Eigen::Isometry3d T_W_B;
    posed.push_back(history.h.lookup(TimePoint{fromSeconds(s.stamp_s)}, T_W_B) == PoseLookup::kOk);
  }
  // Frames before the clock was mapped (the first 1-3 s) have no pose; from the first posed
  // one on, every frame is covered (the last may be newer than the last pose sample).
  std::size_t first = 0;
  while (first < posed.size() && !posed[first]) ++first;
  ASSERT_LT(first + 10, posed.size()) << "fewer than 10 frames covered by the autopilot's pose stream";
  for (std::size_t i = first; i + 1 < posed.size(); ++i)
    EXPECT_TRUE(posed[i]) << "frame " << i << " not covered";
  const double span_s = seen.back().stamp_s - seen.front().stamp_s;
  const double rate_hz = static_cast<double>(seen.size() - 1) / span_s;
  std::printf("world: %zu frames over %.2f s of stamps (%.2f Hz), link up %d, rejects %llu\n", seen.size(),
              span_s, rate_hz, link_up ? 1 : 0,
              static_cast<unsigned long long>(sub.value()->stats().rejects.total()));
  EXPECT_NEAR(rate_hz, 5.0, 1.0);  // the camera rate (stamps, not arrival times)
  EXPECT_EQ(sub.value()->stats().rejects.total(), 0u) << sub.value()->lastRejectReason();

  const std::string summary = readFile(fs::path(out) / "summary.json");
  EXPECT_NE(summary.find("\"targets_found\": 0"), std::string::npos) << summary;
  EXPECT_NE(summary.find("\"collisions\": 0"), std::string::npos) << summary;
}

TEST(SilWorldProcess, JudgesTargetsFromTheOnboardMeshAgainstGroundTruth) {
  // A stand-in for the onboard's telemetry: a small mesh of person-coloured triangles at
  // the scene's ground-truth person, then mode "done". The world must count the person as
  // found (privileged check against its ROI), end early, and exit 0.
  dds::DdsConfig dc = dds::testing::loopbackConfig();
  WorldLayout layout(dc.camera_input.domain_id);
  auto scene =
      sim::loadScene((fs::path(SNBV_SOURCE_DIR) / "config" / "scenes" / "collapsed_room.yaml").string());
  ASSERT_TRUE(scene) << scene.error();
  ASSERT_FALSE(scene.value().truth.empty());
  const Eigen::Vector3f p = scene.value().truth[0].p_W.cast<float>();

  auto participant = dds::Participant::create(dc);
  auto camera = dds::Participant::createCameraInput(dc);
  ASSERT_TRUE(participant && camera);
  auto subscriber =
      dds::FrameSubscriber::create(*camera.value(), [](const DepthImage&, const InstanceMasks&) {});
  auto telemetry = dds::TelemetryPublisher::create(*participant.value());
  ASSERT_TRUE(subscriber && telemetry);
  std::vector<Eigen::Vector3f> tri;
  for (int i = 0; i < 4; ++i) {
    const Eigen::Vector3f o = p + Eigen::Vector3f(0.05f * static_cast<float>(i), 0.0f, 0.0f);
    tri.push_back(o);
    tri.push_back(o + Eigen::Vector3f(0.05f, 0.0f, 0.0f));
    tri.push_back(o + Eigen::Vector3f(0.0f, 0.0f, 0.05f));
  }
  const std::vector<std::array<std::uint8_t, 3>> colours(tri.size(), mapping::classColour(1));  // COCO person

  const std::string out = layout.out();
  const pid_t child = layout.startWorld(dc, "30");
  ASSERT_GE(child, 0);
  // A companion link keeps the autopilot out of its failsafe (which would land the vehicle).
  auto onboard_cfg = config::loadFile(layout.onboard.string(), onboardSchema());
  ASSERT_TRUE(onboard_cfg);
  SteadyClock clock;
  EmulatedBusPort port(clock, layout.bus.string(), layout.bus.string() + ".companion");
  const bool bus_open = openWhenTheHubIsUp(port);
  ASSERT_TRUE(bus_open);
  AutopilotLink link(onboard_cfg.value().link, port, clock);
  const auto t0 = std::chrono::steady_clock::now();
  int status = -1;
  const std::array<dds::TargetReport, 1> targets{dds::TargetReport{"person", dds::TargetState::kFound}};
  for (int tick = 0;; ++tick) {
    link.spinOnce();
    (void)subscriber.value()->poll();
    const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    (void)telemetry.value()->publishMesh(TimePoint{}, tri, colours);
    dds::StatusReport st;
    st.mode = t > 8.0 ? "done" : "search";  // the world has seen the mesh by then
    st.targets = targets;
    (void)telemetry.value()->publishStatus(st);
    if (::waitpid(child, &status, WNOHANG) == child) break;
    if (t > 60.0) {
      ::kill(child, SIGKILL);
      (void)::waitpid(child, &status, 0);
      FAIL() << "the world did not end";
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  const double ended_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0);
  EXPECT_LT(ended_s, 25.0) << "mode 'done' should end the world before its 30 s";
  const std::string summary = readFile(fs::path(out) / "summary.json");
  EXPECT_NE(summary.find("\"targets_found\": 1"), std::string::npos) << summary;
  EXPECT_NE(summary.find("\"completed\": true"), std::string::npos) << summary;
}

}  // namespace
}  // namespace snbv
