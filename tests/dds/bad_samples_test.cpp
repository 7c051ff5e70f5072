// Malformed camera samples written with the raw wire types: each is refused, counted
// under its reason, and the subscriber keeps delivering good frames.

#include <dds/dds.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <vector>

#include "frame_link.hpp"
#include "loopback_env.hpp"
#include "snbv/dds/frames.hpp"
#include "snbv_ros2.h"
#include "test_frame.hpp"

namespace snbv::dds {
namespace {

using namespace snbv::dds::testing;  // FrameLink, loopbackConfig, makeFrame, waitUntil

/// Raw writers on the camera topics, bypassing FramePublisher's checks.
struct RawCamera {
  dds_entity_t depth = 0, info = 0, masks = 0;
  explicit RawCamera(const Participant& p) {
    const auto& t = p.topics();
    const dds_entity_t pp = p.handle();
    depth = dds_create_writer(
        pp, dds_create_topic(pp, &sensor_msgs_msg_dds__Image__desc, t.depth.c_str(), nullptr, nullptr),
        nullptr, nullptr);
    info = dds_create_writer(
        pp,
        dds_create_topic(pp, &sensor_msgs_msg_dds__CameraInfo__desc, t.camera_info.c_str(), nullptr, nullptr),
        nullptr, nullptr);
    masks = dds_create_writer(pp,
                              dds_create_topic(pp, &snbv_msgs_msg_dds__InstanceMasks__desc,
                                               t.instance_masks.c_str(), nullptr, nullptr),
                              nullptr, nullptr);
  }
};

char kFrame[] = "cam";
char k32F[] = "32FC1";
char kPlumb[] = "plumb_bob";

sensor_msgs_msg_dds__CameraInfo_ goodInfo(std::uint32_t w, std::uint32_t h) {
  sensor_msgs_msg_dds__CameraInfo_ ci{};
  ci.header.frame_id = kFrame;
  ci.width = w;
  ci.height = h;
  ci.distortion_model = kPlumb;
  ci.k[0] = 50.0;
  ci.k[2] = w / 2.0;
  ci.k[4] = 50.0;
  ci.k[5] = h / 2.0;
  ci.k[8] = 1.0;
  return ci;
}

struct RawDepth {
  std::vector<std::uint8_t> bytes;
  sensor_msgs_msg_dds__Image_ im{};
  RawDepth(std::uint32_t w, std::uint32_t h, double t_s, char* encoding = k32F) {
    bytes.assign(static_cast<std::size_t>(w) * h * 4, 0);
    im.header.frame_id = kFrame;
    im.header.stamp = {static_cast<std::int32_t>(t_s),
                       static_cast<std::uint32_t>((t_s - std::floor(t_s)) * 1e9 + 0.5)};
    im.width = w;
    im.height = h;
    im.encoding = encoding;
    im.step = w * 4;
    im.data._buffer = bytes.data();
    im.data._length = im.data._maximum = static_cast<std::uint32_t>(bytes.size());
  }
};

struct RawMasks {
  std::vector<std::uint8_t> px;
  snbv_msgs_msg_dds__Detection_ det[2]{{1, 0.9f}, {62, 0.5f}};
  snbv_msgs_msg_dds__InstanceMasks_ m{};
  RawMasks(std::uint32_t w, std::uint32_t h, double t_s, std::uint32_t seq) {
    px.assign(static_cast<std::size_t>(w) * h, kNoMask);
    px[0] = 0;
    px[1] = 1;
    m.header.frame_id = kFrame;
    m.header.stamp = {static_cast<std::int32_t>(t_s),
                      static_cast<std::uint32_t>((t_s - std::floor(t_s)) * 1e9 + 0.5)};
    m.seq = seq;
    m.width = w;
    m.height = h;
    m.fx = m.fy = 40.0;
    m.cx = w / 2.0;
    m.cy = h / 2.0;
    m.mask_index._buffer = px.data();
    m.mask_index._length = m.mask_index._maximum = static_cast<std::uint32_t>(px.size());
    m.detections._buffer = det;
    m.detections._length = m.detections._maximum = 2;
    m.rgb_in_depth.orientation.w = 1.0;
  }
};

TEST(DdsBadSamples, EachIsCountedUnderItsReasonAndGoodFramesStillFlow) {
  DdsConfig c = loopbackConfig();
  c.max_width_px = 128;
  c.max_height_px = 96;
  c.qos.depth_image.history_depth = c.qos.camera_info.history_depth = c.qos.masks.history_depth = 16;
  c.max_samples_per_take = 16;
  FrameLink net(c, false);
  ASSERT_TRUE(net.ready);
  const std::uint64_t& delivered = net.delivered;
  FrameSubscriber& s = *net.sub;
  RawCamera raw(*net.world);
  const auto poll = [&] { (void)s.poll(); };
  const auto matched = [&] {
    dds_publication_matched_status_t st{};
    (void)dds_get_publication_matched_status(raw.masks, &st);
    return st.current_count > 0;
  };
  ASSERT_TRUE(waitUntil(matched, [] {}));
  const FrameRejects& r = s.stats().rejects;

  // A depth image before any camera info.
  RawDepth d0(32, 24, 1.0);
  ASSERT_EQ(dds_write(raw.depth, &d0.im), DDS_RETCODE_OK);
  ASSERT_TRUE(waitUntil([&] { return r.no_camera_info == 1; }, poll)) << s.lastRejectReason();

  // Camera info with NaN intrinsics, then a good one.
  auto nan_info = goodInfo(32, 24);
  nan_info.k[0] = std::nan("");
  ASSERT_EQ(dds_write(raw.info, &nan_info), DDS_RETCODE_OK);
  ASSERT_TRUE(waitUntil([&] { return r.bad_intrinsics == 1; }, poll));
  auto info = goodInfo(32, 24);
  ASSERT_EQ(dds_write(raw.info, &info), DDS_RETCODE_OK);
  ASSERT_TRUE(waitUntil([&] { return s.stats().info_samples == 2; }, poll));

  // Wrong encoding, big-endian, step that disagrees with the data, too large, another size than the info.
  char rgb8[] = "rgb8";
  RawDepth d1(32, 24, 2.0, rgb8);
  ASSERT_EQ(dds_write(raw.depth, &d1.im), DDS_RETCODE_OK);
  RawDepth d2(32, 24, 2.1);
  d2.im.is_bigendian = 1;
  ASSERT_EQ(dds_write(raw.depth, &d2.im), DDS_RETCODE_OK);
  ASSERT_TRUE(waitUntil([&] { return r.wrong_encoding == 2; }, poll));
  RawDepth d3(32, 24, 2.2);
  d3.im.step = 32 * 4 + 8;  // data is 32*4*24 bytes: disagrees
  ASSERT_EQ(dds_write(raw.depth, &d3.im), DDS_RETCODE_OK);
  RawDepth d4(32, 24, 2.3);
  d4.im.height = 25;
  ASSERT_EQ(dds_write(raw.depth, &d4.im), DDS_RETCODE_OK);
  ASSERT_TRUE(waitUntil([&] { return r.bad_size == 2; }, poll));
  RawDepth d5(256, 24, 2.4);
  ASSERT_EQ(dds_write(raw.depth, &d5.im), DDS_RETCODE_OK);
  ASSERT_TRUE(waitUntil([&] { return r.too_large == 1; }, poll));
  RawDepth d6(16, 24, 2.5);
  ASSERT_EQ(dds_write(raw.depth, &d6.im), DDS_RETCODE_OK);
  ASSERT_TRUE(waitUntil([&] { return r.bad_intrinsics == 2; }, poll));

  // Masks: a pixel naming a mask that is not listed; a bad score; a NaN and a non-unit T_C_RGB.
  RawMasks m1(40, 30, 3.0, 1);
  m1.px[5] = 7;
  ASSERT_EQ(dds_write(raw.masks, &m1.m), DDS_RETCODE_OK);
  RawMasks m2(40, 30, 3.1, 2);
  m2.det[1].score = 1.5f;
  ASSERT_EQ(dds_write(raw.masks, &m2.m), DDS_RETCODE_OK);
  ASSERT_TRUE(waitUntil([&] { return r.bad_masks == 2; }, poll));
  RawMasks m3(40, 30, 3.2, 3);
  m3.m.rgb_in_depth.orientation.w = 2.0;  // not a unit quaternion
  ASSERT_EQ(dds_write(raw.masks, &m3.m), DDS_RETCODE_OK);
  RawMasks m4(40, 30, 3.3, 4);
  m4.m.rgb_in_depth.position.x = std::nan("");
  ASSERT_EQ(dds_write(raw.masks, &m4.m), DDS_RETCODE_OK);
  ASSERT_TRUE(waitUntil([&] { return r.bad_pose == 2; }, poll));
  RawMasks m5(40, 30, 3.4, 5);
  m5.m.mask_index._length = 100;  // not width x height
  ASSERT_EQ(dds_write(raw.masks, &m5.m), DDS_RETCODE_OK);
  ASSERT_TRUE(waitUntil([&] { return r.bad_size == 3; }, poll));

  // Mismatched stamps: depth at 4.0 s, masks at 4.5 s, then a good pair at 5.0 s. The
  // depth at 4.0 is unmatched once masks newer than it arrive; so are the masks at 4.5.
  RawDepth d7(32, 24, 4.0);
  ASSERT_EQ(dds_write(raw.depth, &d7.im), DDS_RETCODE_OK);
  ASSERT_TRUE(waitUntil([&] { return s.stats().depth_samples == 8; }, poll));
  RawMasks m6(40, 30, 4.5, 6);
  ASSERT_EQ(dds_write(raw.masks, &m6.m), DDS_RETCODE_OK);
  ASSERT_TRUE(waitUntil([&] { return r.unmatched == 1; }, poll));
  RawDepth d8(32, 24, 5.0);
  RawMasks m7(40, 30, 5.0, 9);  // seq 7 and 8 never sent: a gap of 2
  ASSERT_EQ(dds_write(raw.depth, &d8.im), DDS_RETCODE_OK);
  ASSERT_EQ(dds_write(raw.masks, &m7.m), DDS_RETCODE_OK);
  ASSERT_TRUE(waitUntil([&] { return delivered == 1; }, poll)) << s.lastRejectReason();
  EXPECT_EQ(r.unmatched, 2u);
  EXPECT_EQ(s.stats().seq_gaps, 2u);
  EXPECT_EQ(r.no_camera_info, 1u);
  EXPECT_EQ(r.wrong_encoding, 2u);
  EXPECT_EQ(r.bad_size, 3u);
  EXPECT_EQ(r.too_large, 1u);
  EXPECT_EQ(r.bad_intrinsics, 2u);
  EXPECT_EQ(r.bad_masks, 2u);
  EXPECT_EQ(r.bad_pose, 2u);
  EXPECT_EQ(r.overflow, 0u);
}

TEST(DdsWireTypes, NamesAreTheRos2Ones) {
  EXPECT_STREQ(sensor_msgs_msg_dds__Image__desc.m_typename, "sensor_msgs::msg::dds_::Image_");
  EXPECT_STREQ(sensor_msgs_msg_dds__CameraInfo__desc.m_typename, "sensor_msgs::msg::dds_::CameraInfo_");
  EXPECT_STREQ(geometry_msgs_msg_dds__PoseStamped__desc.m_typename, "geometry_msgs::msg::dds_::PoseStamped_");
  EXPECT_STREQ(nav_msgs_msg_dds__Path__desc.m_typename, "nav_msgs::msg::dds_::Path_");
  EXPECT_STREQ(visualization_msgs_msg_dds__Marker__desc.m_typename, "visualization_msgs::msg::dds_::Marker_");
  EXPECT_STREQ(snbv_msgs_msg_dds__InstanceMasks__desc.m_typename, "snbv_msgs::msg::dds_::InstanceMasks_");
  EXPECT_STREQ(snbv_msgs_msg_dds__Status__desc.m_typename, "snbv_msgs::msg::dds_::Status_");
  EXPECT_EQ(sensor_msgs_msg_dds__Image__desc.m_nkeys, 0u);  // ROS 2 messages have no keys
}

}  // namespace
}  // namespace snbv::dds
