#include "snbv/dds/telemetry.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <vector>

#include "loopback_env.hpp"
#include "snbv/testing/allocation_counter.hpp"

namespace snbv::dds {
namespace {

using testing::loopbackConfig;
using testing::waitUntil;

TEST(DdsTelemetry, LoopbackOfEveryTopic) {
  DdsConfig c = loopbackConfig();
  auto onboard = Participant::create(c);
  auto ground = Participant::create(c);
  ASSERT_TRUE(onboard && ground);
  auto pub = TelemetryPublisher::create(*onboard.value());
  auto sub = TelemetrySubscriber::create(*ground.value());
  ASSERT_TRUE(pub && sub) << (pub ? sub.error() : pub.error());
  TelemetryPublisher& p = *pub.value();
  TelemetrySubscriber& s = *sub.value();
  const TimePoint t{std::chrono::milliseconds(12345)};

  const Eigen::Quaterniond q(Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ()));
  const std::vector<Eigen::Vector3d> path{{0, 0, 1}, {1, 0, 1}, {1, 1, 1.2}};
  const std::vector<double> yaw{0.0, 0.5, 1.0};
  const std::array<TargetReport, 2> targets{TargetReport{"person", TargetState::kFound, {3.0, 4.0, 0.9}},
                                            TargetReport{"sink", TargetState::kPending}};
  StatusReport st;
  st.stamp = t;
  st.mode = "acquisition";
  st.target_index = 0;
  st.targets = targets;
  st.link_state = "up";
  st.frames_integrated = 77;
  st.frames_dropped = 3;
  st.plans = 9;
  st.overruns = 1;
  const std::vector<Eigen::Vector3f> tri{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {0, 1, 1}};
  const std::vector<std::array<std::uint8_t, 3>> rgb(6, {255, 0, 51});

  // Discovery takes a moment: publish until everything has arrived once.
  ASSERT_TRUE(waitUntil([&] { return s.pose() && s.path() && s.status() && s.mesh(); },
                        [&] {
                          (void)p.publishPose(t, {1.0, 2.0, 1.5}, q);
                          (void)p.publishPath(t, path, yaw);
                          (void)p.publishStatus(st);
                          (void)p.publishMesh(t, tri, rgb);
                          (void)s.poll();
                        }));

  const PoseSample& pose = *s.pose();
  EXPECT_EQ(pose.stamp, t);
  EXPECT_EQ(pose.frame_id, "map");
  EXPECT_TRUE(pose.p_W.isApprox(Eigen::Vector3d(1.0, 2.0, 1.5)));
  EXPECT_TRUE(pose.q_W.isApprox(q));

  const PathSample& ps = *s.path();
  ASSERT_EQ(ps.p_W.size(), 3u);
  EXPECT_TRUE(ps.p_W[2].isApprox(path[2]));
  EXPECT_NEAR(ps.yaw_rad[1], 0.5, 1e-12);

  const StatusSample& ss = *s.status();
  EXPECT_EQ(ss.mode, "acquisition");
  ASSERT_EQ(ss.target_classes.size(), 2u);
  EXPECT_EQ(ss.target_classes[0], "person");
  EXPECT_EQ(ss.target_classes[1], "sink");
  EXPECT_EQ(ss.target_state[0], TargetState::kFound);
  EXPECT_TRUE(ss.target_p_W[0].isApprox(Eigen::Vector3d(3.0, 4.0, 0.9)));
  EXPECT_TRUE(std::isnan(ss.target_p_W[1].x()));
  EXPECT_EQ(ss.link_state, "up");
  EXPECT_EQ(ss.frames_integrated, 77u);
  EXPECT_EQ(ss.frames_dropped, 3u);
  EXPECT_EQ(ss.plans, 9u);
  EXPECT_EQ(ss.overruns, 1u);

  const MeshSample& ms = *s.mesh();
  EXPECT_EQ(ms.marker_type, 11);  // TRIANGLE_LIST
  EXPECT_EQ(ms.frame_id, "map");
  ASSERT_EQ(ms.vertices_W.size(), 6u);
  EXPECT_TRUE(ms.vertices_W[4].isApprox(tri[4]));
  ASSERT_EQ(ms.colours.size(), 6u);
  EXPECT_FLOAT_EQ(ms.colours[0][0], 1.0f);
  EXPECT_FLOAT_EQ(ms.colours[0][2], 0.2f);
}

TEST(DdsTelemetry, OversizedPathAndMeshAreCutAndCounted) {
  DdsConfig c = loopbackConfig();
  c.max_path_poses = 4;
  c.max_mesh_triangles = 2;
  c.max_targets = 1;
  auto onboard = Participant::create(c);
  auto ground = Participant::create(c);
  ASSERT_TRUE(onboard && ground);
  auto pub = TelemetryPublisher::create(*onboard.value());
  auto sub = TelemetrySubscriber::create(*ground.value());
  ASSERT_TRUE(pub && sub);
  const std::vector<Eigen::Vector3d> path(10, Eigen::Vector3d::Ones());
  const std::vector<Eigen::Vector3f> tri(30, Eigen::Vector3f::Ones());
  const std::array<TargetReport, 2> targets{TargetReport{"person", TargetState::kSearching},
                                            TargetReport{"sink", TargetState::kPending}};
  StatusReport st;
  st.mode = "search";
  st.targets = targets;
  ASSERT_TRUE(waitUntil([&] { return sub.value()->path() && sub.value()->mesh() && sub.value()->status(); },
                        [&] {
                          (void)pub.value()->publishPath(TimePoint{}, path, {});
                          (void)pub.value()->publishMesh(TimePoint{}, tri, {});
                          (void)pub.value()->publishStatus(st);
                          (void)sub.value()->poll();
                        }));
  EXPECT_EQ(sub.value()->path()->p_W.size(), 4u);
  EXPECT_EQ(sub.value()->mesh()->vertices_W.size(), 6u);
  EXPECT_TRUE(sub.value()->mesh()->colours.empty());
  EXPECT_EQ(sub.value()->status()->target_classes.size(), 1u);
  EXPECT_GE(pub.value()->stats().path_truncated, 1u);
  EXPECT_GE(pub.value()->stats().mesh_truncated, 1u);
  EXPECT_GE(pub.value()->stats().targets_truncated, 1u);
}

TEST(DdsTelemetry, PublishAllocationsAreBounded) {
  // snbv's side of a publish is allocation-free; Cyclone allocates the serialised sample
  // inside dds_write (README, "Memory"). This measures it: a fixed handful of allocations
  // per write plus about one per 4 kB of serialised message.
  DdsConfig c = loopbackConfig();
  auto onboard = Participant::create(c);
  ASSERT_TRUE(onboard);
  auto pub = TelemetryPublisher::create(*onboard.value());
  ASSERT_TRUE(pub);
  const std::vector<Eigen::Vector3f> small(90, Eigen::Vector3f::Ones());
  const std::vector<Eigen::Vector3f> large(9000, Eigen::Vector3f::Ones());
  const auto count = [&](const std::vector<Eigen::Vector3f>& mesh) {
    for (int i = 0; i < 3; ++i) (void)pub.value()->publishMesh(TimePoint{}, mesh, {});
    snbv::testing::AllocationCounter heap;
    for (int i = 0; i < 10; ++i) (void)pub.value()->publishMesh(TimePoint{}, mesh, {});
    return heap.count();
  };
  const std::uint64_t n_small = count(small);
  const std::uint64_t n_large = count(large);
  snbv::testing::AllocationCounter heap;
  for (int i = 0; i < 10; ++i) {
    (void)pub.value()->publishPose(TimePoint{}, Eigen::Vector3d::Zero(), Eigen::Quaterniond::Identity());
  }
  const std::uint64_t n_pose = heap.count();
  std::printf(
      "telemetry: heap allocations per write (Cyclone's serdata): mesh 30 tri %.1f, mesh 3000 tri %.1f, pose "
      "%.1f\n",
      static_cast<double>(n_small) / 10.0, static_cast<double>(n_large) / 10.0,
      static_cast<double>(n_pose) / 10.0);
  // Bounded per write: a few fixed ones plus about one per 4 kB of serialised data.
  EXPECT_LE(n_small, 10u * 8u);
  EXPECT_LE(n_large, 10u * (8u + 9000u * 24u / 2048u));
  EXPECT_LE(n_pose, 10u * 8u);
}

}  // namespace
}  // namespace snbv::dds
