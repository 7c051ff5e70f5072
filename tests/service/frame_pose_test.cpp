// Camera frames as a real camera stack delivers them, into the running service: poses from
// the autopilot's stream (emulated ArduPilot in the SIL world, TIMESYNC for its clock),
// stamps in system time over DDS (realsense2_camera stamps its images with the system
// clock), the frame-age rule in one clock.
#include <gtest/gtest.h>

#include <chrono>
#include <memory>
#include <string>
#include <thread>

#include "loopback_env.hpp"
#include "sil_world.hpp"
#include "snbv/common/logger.hpp"
#include "snbv/common/system_time.hpp"
#include "snbv/config/loader.hpp"
#include "snbv/dds/frames.hpp"
#include "snbv/dds/participant.hpp"
#include "snbv/firmware_bridge/emulated_bus.hpp"
#include "snbv/onboard_config/onboard_config.hpp"
#include "snbv/service/service.hpp"
#include "snbv/service/telemetry.hpp"
#include "test_frame.hpp"

namespace snbv {
namespace {

using namespace std::chrono_literals;

class NullNotifier final : public Notifier {
 public:
  void ready() noexcept override {}
  void status(std::string_view) noexcept override {}
  void watchdog() noexcept override {}
  void stopping() noexcept override {}
};

/// The service on the SIL world's emulated autopilot (no camera: the test brings its frames).
struct Rig {
  snbv::testing::TempDir dir;
  OnboardConfig cfg;
  std::unique_ptr<snbv::testing::SilWorld> world;
  SteadyClock clock;
  std::unique_ptr<EmulatedBusPort> bus;
  FdLogSink sink{2};
  Logger log{clock, sink, 1024, LogLevel::kWarn};
  NullNotifier notifier;
  NullTelemetry telemetry;
  std::unique_ptr<OnboardService> service;

  bool start(std::string& error) {
    auto loaded = loadOnboardConfig(std::string(SNBV_SOURCE_DIR) + "/config/sil_onboard.yaml",
                                    std::string(SNBV_SOURCE_DIR) + "/config/planner/snbv.yaml");
    if (!loaded) {
      error = loaded.error().message();
      return false;
    }
    cfg = std::move(loaded).value();
    cfg.service.load_snapshot = cfg.service.save_snapshot = false;
    cfg.service.mesh_period_s = 0.0;
    customise(cfg);
    snbv::testing::SilWorldOptions wo{"collapsed_room", 0.0, 200.0, dir.path()};
    world = snbv::testing::SilWorld::create(wo, cfg, error);
    if (!world) return false;
    bus = std::make_unique<EmulatedBusPort>(clock, world->hubPath(), dir.path() + "/companion");
    ServiceDeps deps{&clock, bus.get(), &notifier, &telemetry, &log, 1s, nullptr, nullptr};
    auto s = OnboardService::create(cfg, deps);
    if (!s) {
      error = std::string(s.error().message());
      return false;
    }
    service = std::move(s).value();
    if (!world->start([](const DepthImage&, const InstanceMasks&) {}) || !bus->open().isOk() ||
        !service->start().isOk()) {
      error = "start";
      return false;
    }
    return true;
  }
  std::function<void(OnboardConfig&)> customise = [](OnboardConfig&) {};

  /// Waits until the autopilot's clock is mapped (TIMESYNC answers) and poses flow.
  bool waitForClock() {
    for (int i = 0; i < 500; ++i) {
      const ServiceCounters c = service->counters();
      if (c.timesync_samples >= 3 && c.link_state_updates > 20) return true;
      std::this_thread::sleep_for(10ms);
    }
    return false;
  }
  /// Waits until the frames pushed so far are all accounted for by the ingest thread.
  ServiceCounters settle() {
    ServiceCounters c{};
    for (int i = 0; i < 300; ++i) {
      c = service->counters();
      if (c.frames_integrated + c.frames_rejected + c.frames_dropped_stale + c.frames_dropped_no_pose >=
          c.frames_in) {
        break;
      }
      std::this_thread::sleep_for(10ms);
    }
    return c;
  }
  ~Rig() {
    if (service) service->stop();
    if (world) world->stop();
  }
};

TEST(FramePose, FramesOutsideThePoseHistoryAreDroppedAndCountedOthersArePosedFromTheAutopilot) {
  Rig rig;
  rig.customise = [](OnboardConfig& c) {
    c.service.frame_pose.history_samples = 16;  // at 20 Hz: 0.8 s of poses kept
    c.service.max_frame_age_s = 5.0;            // the age rule is not what is tested here
  };
  std::string error;
  ASSERT_TRUE(rig.start(error)) << error;
  ASSERT_TRUE(rig.waitForClock());
  std::this_thread::sleep_for(1s);  // the history fills (0.8 s of poses) once the clock is mapped
  const int w = rig.cfg.perception.camera.depth_width_px, h = rig.cfg.perception.camera.depth_height_px;
  const auto push = [&](Duration from_now) {
    auto f = dds::testing::makeFrame(w, h, 64, 48, rig.clock.now() + from_now, 0.0);
    f.depth.T_W_C = Eigen::Isometry3d::Identity();  // ignored: the pose comes from the autopilot
    return rig.service->pushFrame(f.depth, f.masks);
  };
  ASSERT_TRUE(push(-2s));  // before the 0.8 s the history holds
  ServiceCounters c = rig.settle();
  EXPECT_EQ(c.frames_pose_outside, 1u);
  ASSERT_TRUE(push(1s));  // after the newest pose: waits frame_pose.wait_s, then dropped
  c = rig.settle();
  EXPECT_EQ(c.frames_pose_outside, 2u);
  EXPECT_EQ(c.frames_dropped_no_pose, 2u);
  EXPECT_EQ(c.frames_integrated, 0u);
  ASSERT_TRUE(push(-100ms));  // inside: posed and integrated
  c = rig.settle();
  EXPECT_EQ(c.frames_dropped_no_pose, 2u)
      << "outside " << c.frames_pose_outside << ", gap " << c.frames_pose_gap << ", clock offset "
      << c.clock_offset_s << " s, " << c.timesync_samples << " samples";
  EXPECT_EQ(c.frames_integrated + c.frames_rejected, 1u);
  // The autopilot's clock (its time since its start) is mapped: the offset is minus our
  // steady clock's reading at the world's start, give or take the round trip.
  EXPECT_LT(c.clock_offset_s, 0.0);
  EXPECT_EQ(c.timesync_rejected, 0u);
}

TEST(FramePose, AFrameOlderThanMaxFrameAgeInSystemTimeIsDroppedAndOneFromTheFutureRefused) {
  Rig rig;
  rig.customise = [](OnboardConfig& c) { c.service.frame_pose.source = FramePoseSource::kFrame; };
  std::string error;
  ASSERT_TRUE(rig.start(error)) << error;
  // Camera side and onboard side over DDS, both stamping in system time (CLOCK_REALTIME).
  dds::DdsConfig dc = dds::testing::loopbackConfig();
  auto pw = dds::Participant::create(dc);
  auto po = dds::Participant::create(dc);
  ASSERT_TRUE(pw && po);
  SystemTimeMap system_time(rig.clock);
  auto pub = dds::FramePublisher::create(*pw.value(), &system_time);
  auto sub = dds::FrameSubscriber::create(
      *po.value(), [&](const DepthImage& d, const InstanceMasks& m) { (void)rig.service->pushFrame(d, m); },
      &system_time);
  ASSERT_TRUE(pub && sub);
  ASSERT_TRUE(dds::testing::waitUntil([&] { return pub.value()->matchedReaders() > 0; }, [] {}));
  const int w = rig.cfg.perception.camera.depth_width_px, h = rig.cfg.perception.camera.depth_height_px;
  auto f = dds::testing::makeFrame(w, h, 64, 48, TimePoint{}, 0.0);
  const auto send = [&](Duration from_now) {
    return pub.value()->publishAt(f.depth, f.masks, system_time.systemNow() + from_now).isOk();
  };
  const auto poll = [&] { (void)sub.value()->poll(); };

  ASSERT_GT(rig.cfg.service.max_frame_age_s, 0.2);
  ASSERT_LT(rig.cfg.service.max_frame_age_s, 1.0);
  ASSERT_TRUE(send(-1s));  // a second old in system time: older than max_frame_age_s
  ASSERT_TRUE(
      dds::testing::waitUntil([&] { return rig.service->counters().frames_dropped_stale == 1; }, poll));
  ASSERT_TRUE(send(-50ms));  // fresh: integrated
  ASSERT_TRUE(dds::testing::waitUntil(
      [&] {
        const auto c = rig.service->counters();
        return c.frames_integrated + c.frames_rejected == 1;
      },
      poll));
  ASSERT_TRUE(send(5s));  // from the future: refused by the subscriber, never queued
  // Both the depth image and the masks carry the stamp: each is refused.
  ASSERT_TRUE(dds::testing::waitUntil([&] { return sub.value()->stats().rejects.future_stamp == 2; }, poll));
  EXPECT_EQ(rig.service->counters().frames_in, 2u);
  EXPECT_EQ(rig.service->counters().frames_dropped_stale, 1u);
}

}  // namespace
}  // namespace snbv
