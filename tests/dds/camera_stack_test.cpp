// The camera input as a real camera stack publishes it: configured ROS 2 topic names (the
// realsense2_camera 4.x defaults), system-time stamps, 16UC1 millimetres or 32FC1 metres
// (realsense2_camera publishes 16UC1 with a depth scale of 1 mm: ROS_DEPTH_SCALE 0.001 in
// its constants.h), and the samples a driver must never get into the map.
#include <dds/dds.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "frame_link.hpp"
#include "loopback_env.hpp"
#include "snbv/common/system_time.hpp"
#include "snbv/dds/config_schema.hpp"
#include "snbv/dds/frames.hpp"
#include "snbv/mapping/integrator.hpp"
#include "snbv/mapping/map.hpp"
#include "snbv/mapping/snapshot.hpp"
#include "snbv/testing/allocation_counter.hpp"
#include "snbv_ros2.h"
#include "test_frame.hpp"

namespace snbv::dds {
namespace {

using namespace std::chrono_literals;
using testing::loopbackConfig;
using testing::makeFrame;
using testing::waitUntil;

TEST(DdsCameraTopics, DefaultsAreTheRealSenseDriversAndRelativeNamesGoUnderThePrefix) {
  DdsConfig c;
  const TopicNames t = topicNames(c);
  EXPECT_EQ(t.depth,
            "rt/camera/camera/depth/image_rect_raw");  // ros2 topic: /camera/camera/depth/image_rect_raw
  EXPECT_EQ(t.camera_info, "rt/camera/camera/depth/camera_info");
  EXPECT_EQ(t.instance_masks, "rt/segmentation/instance_masks");
  EXPECT_EQ(t.pose, "rt/snbv/pose");  // telemetry stays under the prefix
  c.topic_prefix = "uav3";
  c.depth_topic = "cam/depth";
  EXPECT_EQ(topicNames(c).depth, "rt/uav3/cam/depth");
  for (const char* bad : {"", "/", "/camera//depth", "/camera/depth/", "/camera/de pth", "/camera/dépth"}) {
    EXPECT_FALSE(rosTopicProblem(bad).empty()) << bad;
    DdsConfig b = loopbackConfig();
    b.depth_topic = bad;
    EXPECT_FALSE(Participant::create(b)) << bad;
  }
}

/// Frames through a publisher and a subscriber that both stamp in system time (injected
/// clocks: steady at 100 s, system at 1.7e9 s).
TEST(DdsCameraStamps, SystemTimeOnTheWireSteadyClockOnBothSides) {
  ManualClock steady{TimePoint{100s}};
  ManualClock system{TimePoint{1'700'000'000s}};
  SystemTimeMap map(steady, &system);
  DdsConfig c = loopbackConfig();
  auto world = Participant::create(c);
  auto onboard = Participant::create(c);
  ASSERT_TRUE(world && onboard);
  std::vector<TimePoint> got;
  auto sub = FrameSubscriber::create(
      *onboard.value(), [&](const DepthImage& d, const InstanceMasks&) { got.push_back(d.stamp); }, &map);
  auto pub = FramePublisher::create(*world.value(), &map);
  // A raw reader sees what is on the wire.
  const dds_entity_t pp = world.value()->handle();
  const dds_entity_t raw =
      dds_create_reader(pp,
                        dds_create_topic(pp, &sensor_msgs_msg_dds__Image__desc,
                                         world.value()->topics().depth.c_str(), nullptr, nullptr),
                        nullptr, nullptr);
  ASSERT_TRUE(sub && pub && raw > 0);
  // The subscriber on all three topics, the raw reader on depth alone.
  ASSERT_TRUE(waitUntil(
      [&] {
        dds_subscription_matched_status_t st{};
        return pub.value()->matchedReaders() > 0 &&
               dds_get_subscription_matched_status(raw, &st) == DDS_RETCODE_OK && st.current_count > 0;
      },
      [] {}));
  auto f = makeFrame(32, 24, 32, 24, steady.now() - 40ms, 0.0);  // taken 40 ms ago
  ASSERT_TRUE(pub.value()->publish(f.depth, f.masks).isOk());
  ASSERT_TRUE(waitUntil([&] { return !got.empty(); }, [&] { (void)sub.value()->poll(); }));
  EXPECT_EQ(got[0], steady.now() - 40ms);
  void* sample = nullptr;
  dds_sample_info_t info{};
  ASSERT_TRUE(waitUntil([&] { return dds_take(raw, &sample, &info, 1, 1) == 1; }, [] {}));
  const auto* im = static_cast<const sensor_msgs_msg_dds__Image_*>(sample);
  EXPECT_EQ(im->header.stamp.sec, 1'700'000'000 - 1);  // system time, 40 ms before the second
  EXPECT_EQ(im->header.stamp.nanosec, 960'000'000u);
  (void)dds_return_loan(raw, &sample, 1);
}

char kFrameId[] = "camera_depth_optical_frame";
char k32F[] = "32FC1";
char kPlumb[] = "plumb_bob";

TEST(DdsCameraStamps, FutureStampsNegativeAndNanDepthAreRefusedAndCounted) {
  ManualClock steady{TimePoint{100s}};
  ManualClock system{TimePoint{1'700'000'000s}};
  SystemTimeMap map(steady, &system);
  DdsConfig c = loopbackConfig();
  c.nan_depth_is_no_reading = false;  // the default: NaN is refused
  auto world = Participant::create(c);
  auto onboard = Participant::create(c);
  ASSERT_TRUE(world && onboard);
  std::uint64_t delivered = 0;
  auto sub = FrameSubscriber::create(
      *onboard.value(), [&](const DepthImage&, const InstanceMasks&) { ++delivered; }, &map);
  ASSERT_TRUE(sub);
  const dds_entity_t pp = world.value()->handle();
  const auto& t = world.value()->topics();
  const dds_entity_t wd = dds_create_writer(
      pp, dds_create_topic(pp, &sensor_msgs_msg_dds__Image__desc, t.depth.c_str(), nullptr, nullptr), nullptr,
      nullptr);
  const dds_entity_t wi = dds_create_writer(
      pp,
      dds_create_topic(pp, &sensor_msgs_msg_dds__CameraInfo__desc, t.camera_info.c_str(), nullptr, nullptr),
      nullptr, nullptr);
  ASSERT_TRUE(wd > 0 && wi > 0);
  ASSERT_TRUE(waitUntil(
      [&] {
        dds_publication_matched_status_t st{};
        (void)dds_get_publication_matched_status(wd, &st);
        return st.current_count > 0;
      },
      [] {}));
  sensor_msgs_msg_dds__CameraInfo_ ci{};
  ci.header.frame_id = kFrameId;
  ci.distortion_model = kPlumb;
  ci.width = 16;
  ci.height = 8;
  ci.k[0] = ci.k[4] = 10.0;
  ci.k[2] = 8.0;
  ci.k[5] = 4.0;
  ci.k[8] = 1.0;
  ASSERT_EQ(dds_write(wi, &ci), DDS_RETCODE_OK);
  ASSERT_TRUE(
      waitUntil([&] { return sub.value()->stats().info_samples == 1; }, [&] { (void)sub.value()->poll(); }));
  std::vector<float> px(16 * 8, 1.0f);
  sensor_msgs_msg_dds__Image_ im{};
  im.header.frame_id = kFrameId;
  im.width = 16;
  im.height = 8;
  im.encoding = k32F;
  im.step = 16 * 4;
  im.data._buffer = reinterpret_cast<std::uint8_t*>(px.data());
  im.data._length = im.data._maximum = static_cast<std::uint32_t>(px.size() * 4);
  const FrameRejects& r = sub.value()->stats().rejects;
  const auto poll = [&] { (void)sub.value()->poll(); };
  // 1 s ahead of our system time (max_stamp_future_s 0.1).
  im.header.stamp = {1'700'000'001, 0};
  ASSERT_EQ(dds_write(wd, &im), DDS_RETCODE_OK);
  ASSERT_TRUE(waitUntil([&] { return r.future_stamp == 1; }, poll)) << sub.value()->lastRejectReason();
  im.header.stamp = {1'699'999'999, 500'000'000};
  px[37] = -0.5f;  // negative depth
  ASSERT_EQ(dds_write(wd, &im), DDS_RETCODE_OK);
  ASSERT_TRUE(waitUntil([&] { return r.bad_depth == 1; }, poll));
  px[37] = std::nanf("");  // NaN (refused unless nan_depth_is_no_reading)
  ASSERT_EQ(dds_write(wd, &im), DDS_RETCODE_OK);
  ASSERT_TRUE(waitUntil([&] { return r.bad_depth == 2; }, poll));
  im.step = 16 * 4 + 4;  // step disagrees with the data length
  ASSERT_EQ(dds_write(wd, &im), DDS_RETCODE_OK);
  ASSERT_TRUE(waitUntil([&] { return r.bad_size == 1; }, poll));
  EXPECT_EQ(r.total(), 4u);
  EXPECT_EQ(delivered, 0u);
  EXPECT_STREQ(sub.value()->lastRejectReason(), "depth: step, width, height and data length disagree");
}

/// Integrates every frame the subscriber delivers into a map of its own; returns the
/// map's snapshot bytes.
std::string mapOf(DepthEncoding encoding, const std::vector<testing::TestFrame>& frames,
                  const std::string& path) {
  DdsConfig c = loopbackConfig();
  c.depth_encoding = encoding;
  auto world = Participant::create(c);
  auto onboard = Participant::create(c);
  if (!world || !onboard) return {};
  MappingConfig mc;
  mc.voxel_size_m = 0.05;
  mc.pool_blocks = 2048;
  auto map = mapping::SemanticTsdfMap::create(mc);
  if (!map) return {};
  auto integrator = mapping::DepthIntegrator::create(*map.value());
  if (!integrator) return {};
  std::size_t delivered = 0;
  auto sub = FrameSubscriber::create(*onboard.value(), [&](const DepthImage& d, const InstanceMasks&) {
    ++delivered;
    (void)integrator.value()->integrate(d, nullptr);
  });
  auto pub = FramePublisher::create(*world.value());
  if (!sub || !pub || !waitUntil([&] { return pub.value()->matchedReaders() > 0; }, [] {})) return {};
  for (const auto& f : frames) {
    const std::size_t before = delivered;
    if (!pub.value()->publish(f.depth, f.masks).isOk()) return {};
    if (!waitUntil([&] { return delivered > before; }, [&] { (void)sub.value()->poll(); })) return {};
  }
  if (!mapping::saveSnapshot(*map.value(), path.c_str()).isOk()) return {};
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

TEST(DdsCameraDepth, MillimetresAndMetresGiveTheSameMap) {
  // Depths on the millimetre grid (as a RealSense measures them), 0 = no reading, seen from
  // three poses: 16UC1 carries them exactly, so both maps must be identical bit for bit.
  std::vector<testing::TestFrame> frames;
  for (int i = 0; i < 3; ++i) {
    frames.push_back(makeFrame(64, 48, 64, 48, TimePoint{std::chrono::milliseconds(100 * (i + 1))}, 0.2 * i));
    auto& f = frames.back();
    for (std::size_t k = 0; k < f.depth_m.size(); ++k) {
      const int mm = k % 97 == 0 ? 0 : 1200 + static_cast<int>((k * 37) % 900);
      f.depth_m[k] = static_cast<float>(mm) * 0.001f;
    }
  }
  const std::string dir = ::testing::TempDir();
  const std::string a = mapOf(DepthEncoding::k16UC1, frames, dir + "/map16.snbvmap");
  const std::string b = mapOf(DepthEncoding::k32FC1, frames, dir + "/map32.snbvmap");
  ASSERT_GT(a.size(), 1000u);  // a map with blocks in it
  EXPECT_EQ(a.size(), b.size());
  EXPECT_TRUE(a == b) << "16UC1 and 32FC1 frames built different maps";
}

TEST(DdsCameraDepth, PollAllocatesNothingAfterWarmUpWithSystemTimeAndMillimetres) {
  DdsConfig c = loopbackConfig();
  c.depth_encoding = DepthEncoding::k16UC1;
  SteadyClock steady;
  SystemTimeMap map(steady);
  auto world = Participant::create(c);
  auto onboard = Participant::create(c);
  ASSERT_TRUE(world && onboard);
  std::uint64_t delivered = 0;
  auto sub = FrameSubscriber::create(
      *onboard.value(), [&](const DepthImage&, const InstanceMasks&) { ++delivered; }, &map);
  auto pub = FramePublisher::create(*world.value(), &map);
  ASSERT_TRUE(sub && pub);
  ASSERT_TRUE(waitUntil([&] { return pub.value()->matchedReaders() > 0; }, [] {}));
  auto f = makeFrame(320, 240, 320, 240, TimePoint{}, 0.0);
  std::uint64_t poll_allocations = 0;
  for (int i = 0; i < 30; ++i) {
    f.depth.stamp = f.masks.stamp = steady.now();
    ASSERT_TRUE(pub.value()->publish(f.depth, f.masks).isOk());
    const std::uint64_t before = delivered;
    ASSERT_TRUE(waitUntil([&] { return delivered > before; },
                          [&] {
                            snbv::testing::AllocationCounter heap;
                            (void)map.refresh();
                            (void)sub.value()->poll();
                            if (i >= 5) poll_allocations += heap.count();
                          }));
  }
  EXPECT_EQ(poll_allocations, 0u) << "heap allocations per frame on the system-time, 16UC1 path";
  EXPECT_EQ(sub.value()->stats().rejects.total(), 0u) << sub.value()->lastRejectReason();
}

}  // namespace
}  // namespace snbv::dds
