// Every topic's QoS from dds.qos: reliability, durability and history depth per topic, with
// defaults that match realsense2_camera 4.x as it ships (constants.h: IMAGE_QOS
// "SYSTEM_DEFAULT" for images, DEFAULT_QOS "DEFAULT" for camera info; both RELIABLE and
// VOLATILE) and latched telemetry where a late viewer needs the latest sample (status, map
// mesh: TRANSIENT_LOCAL depth 1, as a ROS 2 map server latches its map).
#include <gtest/gtest.h>

#include <array>
#include <thread>
#include <vector>

#include "frame_link.hpp"
#include "loopback_env.hpp"
#include "snbv/config/loader.hpp"
#include "snbv/dds/config_schema.hpp"
#include "snbv/dds/frames.hpp"
#include "snbv/dds/telemetry.hpp"
#include "test_frame.hpp"

namespace snbv::dds {
namespace {

using testing::loopbackConfig;
using testing::makeFrame;
using testing::waitUntil;

TEST(DdsQos, DefaultsMatchTheRealSenseDriverAndLatchStatusAndMesh) {
  const DdsQosConfig q;
  for (const TopicQos* t : {&q.depth_image, &q.camera_info, &q.masks, &q.pose, &q.path}) {
    EXPECT_EQ(t->reliability, Reliability::kReliable);
    EXPECT_EQ(t->durability, Durability::kVolatile);  // a volatile reader matches any writer's durability
    EXPECT_EQ(t->history_depth, 2);
  }
  for (const TopicQos* t : {&q.status, &q.map_mesh}) {
    EXPECT_EQ(t->durability, Durability::kTransientLocal);
    EXPECT_EQ(t->history_depth, 1);
  }
  DdsConfig c;
  auto ok = config::loadTextInto(
      "qos:\n  depth_image: {reliability: best_effort, history_depth: 5}\n  map_mesh: {durability: "
      "volatile}\n",
      "test", ddsSchema(), &c);
  ASSERT_TRUE(ok) << ok.error().message();
  EXPECT_EQ(c.qos.depth_image.reliability, Reliability::kBestEffort);
  EXPECT_EQ(c.qos.depth_image.history_depth, 5);
  EXPECT_EQ(c.qos.map_mesh.durability, Durability::kVolatile);
  EXPECT_EQ(c.qos.camera_info.reliability, Reliability::kReliable);  // the others keep their defaults
  DdsConfig d;
  EXPECT_FALSE(config::loadTextInto("qos:\n  pose: {reliability: sometimes}\n", "test", ddsSchema(), &d));
  EXPECT_FALSE(config::loadTextInto("qos:\n  status: {durability: persistent}\n", "test", ddsSchema(), &d));
  EXPECT_FALSE(config::loadTextInto("qos:\n  lidar: {history_depth: 2}\n", "test", ddsSchema(), &d));
}

// A ground station that starts after the vehicle published (rviz2 opened late, a reconnect)
// gets the latest status and map mesh at once, without waiting for the next ones.
TEST(DdsQos, AGroundStationJoiningLateGetsTheLatestStatusAndMesh) {
  DdsConfig c = loopbackConfig();
  auto onboard = Participant::create(c);
  ASSERT_TRUE(onboard);
  auto pub = TelemetryPublisher::create(*onboard.value());
  ASSERT_TRUE(pub);
  StatusReport st;
  st.stamp = TimePoint{std::chrono::seconds(42)};
  st.mode = "search";
  st.link_state = "up";
  st.frames_integrated = 1234;
  ASSERT_TRUE(pub.value()->publishStatus(st).isOk());
  const std::vector<Eigen::Vector3f> tri{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  const std::vector<std::array<std::uint8_t, 3>> rgb(3, {10, 20, 30});
  ASSERT_TRUE(pub.value()->publishMesh(st.stamp, tri, rgb).isOk());
  ASSERT_TRUE(pub.value()->publishPose(st.stamp, {1.0, 2.0, 3.0}, Eigen::Quaterniond::Identity()).isOk());

  // Nothing more is published from here on.
  auto ground = Participant::create(c);
  ASSERT_TRUE(ground);
  auto sub = TelemetrySubscriber::create(*ground.value());
  ASSERT_TRUE(sub);
  ASSERT_TRUE(waitUntil([&] { return sub.value()->status() && sub.value()->mesh(); },
                        [&] { (void)sub.value()->poll(); }, 5.0))
      << "status " << sub.value()->status().has_value() << ", mesh " << sub.value()->mesh().has_value();
  EXPECT_EQ(sub.value()->status()->frames_integrated, 1234u);
  EXPECT_EQ(sub.value()->status()->mode, "search");
  EXPECT_EQ(sub.value()->mesh()->vertices_W.size(), 3u);
  EXPECT_FALSE(sub.value()->pose()) << "pose is volatile: only new poses reach a late reader";
}

// A camera driver set to SENSOR_DATA (best effort, e.g. realsense2_camera with
// depth_module.depth_qos:=SENSOR_DATA) is not matched by the default reliable readers (DDS:
// a reliable request is not met by a best-effort offer); with qos.*.reliability:
// best_effort its frames arrive.
TEST(DdsQos, ABestEffortCameraIsMatchedOnlyByBestEffortReaders) {
  DdsConfig camera = loopbackConfig();
  for (TopicQos* t : {&camera.qos.depth_image, &camera.qos.camera_info, &camera.qos.masks}) {
    t->reliability = Reliability::kBestEffort;
  }
  auto camera_pp = Participant::create(camera);
  ASSERT_TRUE(camera_pp);
  auto pub = FramePublisher::create(*camera_pp.value());
  ASSERT_TRUE(pub);

  DdsConfig strict = loopbackConfig();  // the defaults: reliable
  auto strict_pp = Participant::create(strict);
  ASSERT_TRUE(strict_pp);
  std::size_t strict_frames = 0;
  auto strict_sub = FrameSubscriber::create(
      *strict_pp.value(), [&](const DepthImage&, const InstanceMasks&) { ++strict_frames; });
  ASSERT_TRUE(strict_sub);
  EXPECT_FALSE(waitUntil([&] { return pub.value()->matchedReaders() > 0; }, [] {}, 1.5))
      << "a reliable reader matched a best-effort writer";

  auto lenient_pp = Participant::create(camera);
  ASSERT_TRUE(lenient_pp);
  std::size_t lenient_frames = 0;
  auto lenient_sub = FrameSubscriber::create(
      *lenient_pp.value(), [&](const DepthImage&, const InstanceMasks&) { ++lenient_frames; });
  ASSERT_TRUE(lenient_sub);
  ASSERT_TRUE(waitUntil([&] { return pub.value()->matchedReaders() > 0; }, [] {}));
  auto f = makeFrame(32, 24, 32, 24, TimePoint{std::chrono::seconds(1)}, 0.0);
  ASSERT_TRUE(waitUntil([&] { return lenient_frames >= 3; },
                        [&] {
                          f.depth.stamp += std::chrono::milliseconds(100);
                          f.masks.stamp = f.depth.stamp;
                          (void)pub.value()->publish(f.depth, f.masks);
                          std::this_thread::sleep_for(std::chrono::milliseconds(20));
                          (void)lenient_sub.value()->poll();
                          (void)strict_sub.value()->poll();
                        }));
  EXPECT_EQ(strict_frames, 0u);
  EXPECT_EQ(strict_sub.value()->stats().depth_samples, 0u);
}

}  // namespace
}  // namespace snbv::dds
