#include "snbv/dds/frames.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <thread>
#include <vector>

#include "frame_link.hpp"
#include "loopback_env.hpp"
#include "snbv/testing/allocation_counter.hpp"
#include "test_frame.hpp"

namespace snbv::dds {
namespace {

using namespace snbv::dds::testing;  // FrameLink, loopbackConfig, makeFrame, waitUntil

struct Received {
  TimePoint stamp{};
  PinholeIntrinsics depth_k{};
  PinholeIntrinsics rgb_k{};
  std::vector<float> depth_m;
  std::vector<std::uint8_t> mask_index;
  int mask_count = 0;
  InstanceDetection det[2]{};
  Eigen::Isometry3d T_W_C = Eigen::Isometry3d::Identity();
};

void roundTrip(DepthEncoding encoding) {
  DdsConfig c = loopbackConfig();
  c.depth_encoding = encoding;
  auto world = Participant::create(c);
  auto onboard = Participant::create(c);
  ASSERT_TRUE(world && onboard);
  std::vector<Received> got;
  auto sub = FrameSubscriber::create(*onboard.value(), [&](const DepthImage& d, const InstanceMasks& m) {
    Received r;
    r.stamp = d.stamp;
    r.depth_k = d.intrinsics;
    r.rgb_k = m.intrinsics;
    r.depth_m.assign(d.depth_m, d.depth_m + d.intrinsics.width_px * d.intrinsics.height_px);
    r.mask_index.assign(m.mask_index, m.mask_index + m.intrinsics.width_px * m.intrinsics.height_px);
    r.mask_count = m.mask_count;
    r.det[0] = m.detections[0];
    r.det[1] = m.detections[1];
    r.T_W_C = d.T_W_C;
    got.push_back(std::move(r));
  });
  auto pub = FramePublisher::create(*world.value());
  ASSERT_TRUE(sub && pub) << (sub ? pub.error() : sub.error());
  ASSERT_TRUE(waitUntil([&] { return pub.value()->matchedReaders() > 0; }, [] {}));

  std::vector<testing::TestFrame> sent;
  for (int i = 0; i < 4; ++i)
    sent.push_back(makeFrame(64, 48, 80, 60, TimePoint{std::chrono::milliseconds(200 * (i + 1))}, i));
  for (auto& f : sent) {
    ASSERT_TRUE(pub.value()->publish(f.depth, f.masks).isOk());
    // One frame at a time: a history depth of 2 must not overwrite anything in this test.
    const std::size_t before = got.size();
    ASSERT_TRUE(waitUntil([&] { return got.size() > before; }, [&] { (void)sub.value()->poll(); }));
  }
  ASSERT_EQ(got.size(), sent.size());
  for (std::size_t i = 0; i < sent.size(); ++i) {
    const auto& s = sent[i];
    const auto& r = got[i];
    EXPECT_EQ(r.stamp, s.depth.stamp);
    EXPECT_EQ(r.depth_k.width_px, 64);
    EXPECT_EQ(r.depth_k.height_px, 48);
    EXPECT_DOUBLE_EQ(r.depth_k.fx_px, s.depth.intrinsics.fx_px);
    EXPECT_DOUBLE_EQ(r.depth_k.cy_px, s.depth.intrinsics.cy_px);
    EXPECT_EQ(r.rgb_k.width_px, 80);
    EXPECT_DOUBLE_EQ(r.rgb_k.fx_px, s.masks.intrinsics.fx_px);
    ASSERT_EQ(r.depth_m.size(), s.depth_m.size());
    if (encoding == DepthEncoding::k32FC1) {
      EXPECT_TRUE(std::isnan(r.depth_m[0]));
    } else {
      EXPECT_EQ(r.depth_m[0], 0.0f);  // 16UC1 has no NaN: 0 is "no reading"
    }
    for (std::size_t k = 1; k < r.depth_m.size(); ++k) {
      ASSERT_NEAR(r.depth_m[k], s.depth_m[k], encoding == DepthEncoding::k32FC1 ? 0.0f : 0.0005f) << k;
    }
    EXPECT_EQ(r.mask_index, s.mask_index);
    EXPECT_EQ(r.mask_count, 2);
    EXPECT_EQ(r.det[0].class_id, 1);
    EXPECT_FLOAT_EQ(r.det[1].score, 0.6f);
    // The camera side's pose never crosses the wire (the service poses frames from the
    // autopilot's stream): the frame arrives unposed.
    ASSERT_FALSE(s.depth.T_W_C.isApprox(Eigen::Isometry3d::Identity()));
    EXPECT_TRUE(r.T_W_C.matrix() == Eigen::Matrix4d::Identity());
  }
  const auto& st = sub.value()->stats();
  EXPECT_EQ(st.frames_delivered, sent.size());
  EXPECT_EQ(st.rejects.total(), 0u) << sub.value()->lastRejectReason();
  EXPECT_EQ(st.seq_gaps, 0u);
}

TEST(DdsFrames, LoopbackFloatDepth) {
  roundTrip(DepthEncoding::k32FC1);
}
TEST(DdsFrames, LoopbackMillimetreDepth) {
  roundTrip(DepthEncoding::k16UC1);
}

TEST(DdsFrames, PollAllocatesNothingAfterWarmUp) {
  DdsConfig c = loopbackConfig();
  FrameLink net(c, true);
  ASSERT_TRUE(net.ready);
  const std::uint64_t& delivered = net.delivered;
  auto f = makeFrame(320, 240, 320, 240, TimePoint{std::chrono::seconds(1)}, 0.0);
  std::uint64_t poll_allocations = 0;
  for (int i = 0; i < 30; ++i) {
    f.depth.stamp = f.masks.stamp = TimePoint{std::chrono::milliseconds(100 * (i + 1))};
    ASSERT_TRUE(net.pub->publish(f.depth, f.masks).isOk());
    const std::uint64_t before = delivered;
    ASSERT_TRUE(waitUntil([&] { return delivered > before; },
                          [&] {
                            snbv::testing::AllocationCounter heap;
                            (void)net.sub->poll();
                            if (i >= 5) poll_allocations += heap.count();  // after warm-up
                          }));
  }
  const std::uint64_t counted = poll_allocations;
  EXPECT_EQ(counted, 0u) << "heap allocations in FrameSubscriber::poll() after warm-up";
  EXPECT_EQ(net.sub->stats().rejects.total(), 0u) << net.sub->lastRejectReason();
}

TEST(DdsFrames, SurvivesAWriterGoingAwayAndANewOneComing) {
  // A writer's disappearance reaches the readers as invalid-data samples, which Cyclone
  // delivers by clearing the sample buffers we lent it; the next take must still work.
  DdsConfig c = loopbackConfig();
  auto onboard = Participant::create(c);
  ASSERT_TRUE(onboard);
  std::size_t delivered = 0;
  auto sub = FrameSubscriber::create(*onboard.value(),
                                     [&](const DepthImage&, const InstanceMasks&) { ++delivered; });
  ASSERT_TRUE(sub);
  auto f = makeFrame(64, 48, 64, 48, TimePoint{std::chrono::seconds(1)}, 0.0);
  for (int round = 0; round < 3; ++round) {
    auto world = Participant::create(c);
    ASSERT_TRUE(world);
    auto pub = FramePublisher::create(*world.value());
    ASSERT_TRUE(pub);
    ASSERT_TRUE(
        waitUntil([&] { return pub.value()->matchedReaders() > 0; }, [&] { (void)sub.value()->poll(); }));
    f.depth.stamp = f.masks.stamp = TimePoint{std::chrono::seconds(round + 1)};
    ASSERT_TRUE(pub.value()->publish(f.depth, f.masks).isOk());
    ASSERT_TRUE(waitUntil([&] { return delivered == static_cast<std::size_t>(round + 1); },
                          [&] { (void)sub.value()->poll(); }));
    pub.value().reset();
    world.value().reset();
    for (int i = 0; i < 20; ++i) {
      (void)sub.value()->poll();
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
  }
  EXPECT_EQ(delivered, 3u);
  EXPECT_EQ(sub.value()->stats().rejects.total(), 0u) << sub.value()->lastRejectReason();
}

TEST(DdsFrames, TopicNamesFollowRos2) {
  const TopicNames t = topicNames("snbv");
  EXPECT_EQ(t.depth, "rt/snbv/camera/depth");
  EXPECT_EQ(t.camera_info, "rt/snbv/camera/camera_info");
  EXPECT_EQ(t.instance_masks, "rt/snbv/camera/instance_masks");
  EXPECT_EQ(t.pose, "rt/snbv/pose");
  EXPECT_EQ(t.path, "rt/snbv/path");
  EXPECT_EQ(t.status, "rt/snbv/status");
  EXPECT_EQ(t.map_mesh, "rt/snbv/map_mesh");
}

}  // namespace
}  // namespace snbv::dds
