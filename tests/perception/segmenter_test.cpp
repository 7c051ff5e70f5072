#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <map>
#include <random>

#include "frame_fixture.hpp"
#include "snbv/perception/depth_segmenter.hpp"

namespace snbv {
namespace {

using testing::Rig;
using testing::Scene;

/// How one scene object came out of segmentation.
struct ObjectSegments {
  int majority_segment = kNoSegment;
  double purity = 0.0;         // share of the object's segmented pixels in that segment
  double coverage = 0.0;       // share of the object's pixels that got any segment
  double contamination = 0.0;  // share of that segment's pixels belonging to other objects
};

ObjectSegments analyse(const SegmentImage& seg, const std::vector<int>& object, int which) {
  std::map<int, int> hist;
  int total = 0;
  int segmented = 0;
  for (std::size_t i = 0; i < object.size(); ++i) {
    if (object[i] != which) continue;
    ++total;
    if (seg.segment[i] == kNoSegment) continue;
    ++segmented;
    ++hist[seg.segment[i]];
  }
  ObjectSegments r;
  int best = 0;
  for (const auto& [s, n] : hist) {
    if (n > best) {
      best = n;
      r.majority_segment = s;
    }
  }
  if (segmented == 0) return r;
  r.purity = static_cast<double>(best) / segmented;
  r.coverage = static_cast<double>(segmented) / total;
  int in_segment = 0;
  int foreign = 0;
  for (std::size_t i = 0; i < object.size(); ++i) {
    if (seg.segment[i] != r.majority_segment) continue;
    ++in_segment;
    foreign += object[i] != which ? 1 : 0;
  }
  r.contamination = static_cast<double>(foreign) / in_segment;
  return r;
}

TEST(DepthSegmenter, FrontoParallelWallIsOneSegment) {
  Rig rig;
  const Scene scene = testing::roomScene(/*floor=*/false);
  testing::Frame f = testing::renderFrame(scene, rig, testing::lookAt({0, 0, 1.2}, {3, 0, 1.2}), {});
  DepthSegmenter seg(rig.config.camera, rig.config.segmentation);
  ASSERT_TRUE(seg.segment(f.image).isOk());
  const SegmentImage s = seg.segments();
  EXPECT_EQ(s.segment_count, 1);
  EXPECT_EQ(seg.lastFrame().invalid_depth_px, 0u);
  EXPECT_EQ(seg.lastFrame().depth_edge_px, 0u);
  EXPECT_EQ(seg.lastFrame().concave_edge_px, 0u);
  const ObjectSegments wall = analyse(s, f.depth_object, testing::kWall);
  EXPECT_EQ(wall.coverage, 1.0);
  // Normals of the wall face the camera: (0, 0, −1) in C.
  const float* n = seg.normals();
  const std::size_t centre = static_cast<std::size_t>(60 * 212 + 106);
  EXPECT_NEAR(n[3 * centre + 2], -1.0f, 1e-4f);
}

TEST(DepthSegmenter, ConcaveCornerSplitsFloorFromWall) {
  Rig rig;
  const Scene scene = testing::roomScene();
  testing::Frame f = testing::renderFrame(scene, rig, testing::defaultPose(), {});
  DepthSegmenter seg(rig.config.camera, rig.config.segmentation);
  ASSERT_TRUE(seg.segment(f.image).isOk());
  const SegmentImage s = seg.segments();
  const ObjectSegments wall = analyse(s, f.depth_object, testing::kWall);
  const ObjectSegments floor = analyse(s, f.depth_object, testing::kFloor);
  EXPECT_EQ(s.segment_count, 2);
  EXPECT_NE(wall.majority_segment, floor.majority_segment);
  EXPECT_GT(seg.lastFrame().concave_edge_px, 0u);
  EXPECT_EQ(seg.lastFrame().depth_edge_px, 0u);  // the corner is continuous in depth
  EXPECT_GE(wall.purity, 0.98);
  EXPECT_GE(floor.purity, 0.98);
  EXPECT_GE(wall.coverage, 0.98);  // edge pixels grown back into their segments
  EXPECT_GE(floor.coverage, 0.98);
  EXPECT_LE(wall.contamination, 0.02);
  EXPECT_LE(floor.contamination, 0.02);
}

TEST(DepthSegmenter, BoxInFrontOfWallIsItsOwnConvexSegment) {
  Rig rig;
  Scene scene = testing::roomScene();
  // A box standing on the floor; from 1.8 m up the camera sees its top and front faces,
  // which meet in a convex fold and so stay one segment. (Seen at grazing incidence, a
  // face's depth changes by more than depth_discontinuity_ratio per pixel at this small
  // test resolution and would be cut up; see README, limitations.)
  scene.boxes.push_back({{1.8, -0.35, 0.0}, {2.3, 0.35, 0.7}, testing::kBoxA});
  testing::Frame f = testing::renderFrame(scene, rig, testing::lookAt({0, 0, 1.8}, {3, 0, 0.3}), {});
  DepthSegmenter seg(rig.config.camera, rig.config.segmentation);
  ASSERT_TRUE(seg.segment(f.image).isOk());
  const SegmentImage s = seg.segments();
  const ObjectSegments wall = analyse(s, f.depth_object, testing::kWall);
  const ObjectSegments floor = analyse(s, f.depth_object, testing::kFloor);
  const ObjectSegments box = analyse(s, f.depth_object, testing::kBoxA);
  EXPECT_GT(seg.lastFrame().depth_edge_px, 0u);
  EXPECT_NE(box.majority_segment, wall.majority_segment);
  EXPECT_NE(box.majority_segment, floor.majority_segment);
  EXPECT_GE(box.purity, 0.97);
  EXPECT_GE(box.coverage, 0.95);
  EXPECT_LE(box.contamination, 0.03);
  EXPECT_GE(wall.purity, 0.97);
  EXPECT_LE(wall.contamination, 0.03);
  // The floor is cut in two by the box's base only where the box stands on it; its
  // majority part still must not leak into the box.
  EXPECT_LE(floor.contamination, 0.03);
}

TEST(DepthSegmenter, NoisyPlanesStayWhole) {
  // RealSense-like noise, σ = 1 mm · z² (m): a plane must not shatter into pieces.
  Rig rig;
  const Scene scene = testing::roomScene();
  testing::Frame f = testing::renderFrame(scene, rig, testing::defaultPose(), {});
  std::mt19937 rng(7);
  std::normal_distribution<float> noise(0.0f, 1.0f);
  for (float& z : f.depth) z += 0.001f * z * z * noise(rng);
  DepthSegmenter seg(rig.config.camera, rig.config.segmentation);
  ASSERT_TRUE(seg.segment(f.image).isOk());
  const SegmentImage s = seg.segments();
  const ObjectSegments wall = analyse(s, f.depth_object, testing::kWall);
  const ObjectSegments floor = analyse(s, f.depth_object, testing::kFloor);
  EXPECT_NE(wall.majority_segment, floor.majority_segment);
  EXPECT_GE(wall.purity * wall.coverage, 0.9);
  EXPECT_GE(floor.purity * floor.coverage, 0.9);
}

TEST(DepthSegmenter, InvalidDepthPixelsGetNoSegmentAndAreCounted) {
  Rig rig;
  const Scene scene = testing::roomScene(false);
  testing::Frame f = testing::renderFrame(scene, rig, testing::lookAt({0, 0, 1.2}, {3, 0, 1.2}), {});
  const float bad[] = {0.0f,
                       -1.0f,
                       std::numeric_limits<float>::quiet_NaN(),
                       std::numeric_limits<float>::infinity(),
                       -std::numeric_limits<float>::infinity(),
                       7.0f,    // beyond max_range_m = 5
                       0.05f};  // nearer than min_range_m = 0.1
  const std::size_t at[] = {0, 500, 3000, 7000, 9001, 12000, 25439};
  for (std::size_t k = 0; k < std::size(bad); ++k) f.depth[at[k]] = bad[k];
  DepthSegmenter seg(rig.config.camera, rig.config.segmentation);
  ASSERT_TRUE(seg.segment(f.image).isOk());
  const SegmentImage s = seg.segments();
  EXPECT_EQ(seg.lastFrame().invalid_depth_px, std::size(bad));
  EXPECT_EQ(seg.stats().invalid_depth_px, std::size(bad));
  for (const std::size_t i : at) {
    EXPECT_EQ(s.segment[i], kNoSegment) << i;
    EXPECT_EQ(s.depth_m[i], 0.0f) << i;
  }
  EXPECT_EQ(s.segment_count, 1);  // isolated holes do not split the wall
}

TEST(DepthSegmenter, RejectsWrongSizeAndBadIntrinsicsKeepingTheLastResult) {
  Rig rig;
  const Scene scene = testing::roomScene();
  testing::Frame f = testing::renderFrame(scene, rig, testing::defaultPose(), {});
  DepthSegmenter seg(rig.config.camera, rig.config.segmentation);
  ASSERT_TRUE(seg.segment(f.image).isOk());
  const SegmentImage before = seg.segments();
  const std::vector<std::int32_t> kept(before.segment, before.segment + f.depth.size());

  DepthImage wrong = f.image;
  wrong.intrinsics.width_px = 100;
  EXPECT_EQ(seg.segment(wrong).code(), StatusCode::kInvalidArgument);
  wrong = f.image;
  wrong.intrinsics.fx_px = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(seg.segment(wrong).code(), StatusCode::kInvalidArgument);
  wrong = f.image;
  wrong.intrinsics.fy_px = -5.0;
  EXPECT_EQ(seg.segment(wrong).code(), StatusCode::kInvalidArgument);
  wrong = f.image;
  wrong.depth_m = nullptr;
  EXPECT_EQ(seg.segment(wrong).code(), StatusCode::kInvalidArgument);

  EXPECT_EQ(seg.stats().rejected_frames, 4u);
  EXPECT_EQ(seg.stats().frames, 1u);
  const SegmentImage after = seg.segments();
  EXPECT_TRUE(std::equal(kept.begin(), kept.end(), after.segment));
}

TEST(DepthSegmenter, SegmentCapacityIsCountedNotExceeded) {
  Rig rig;
  rig.config.segmentation.max_segments = 2;
  Scene scene = testing::roomScene();
  scene.boxes.push_back({{1.8, -0.9, 0.0}, {2.2, -0.5, 0.6}, testing::kBoxA});
  scene.boxes.push_back({{1.8, 0.5, 0.0}, {2.2, 0.9, 0.6}, testing::kBoxB});
  testing::Frame f = testing::renderFrame(scene, rig, testing::defaultPose(), {});
  DepthSegmenter seg(rig.config.camera, rig.config.segmentation);
  ASSERT_TRUE(seg.segment(f.image).isOk());
  EXPECT_EQ(seg.segments().segment_count, 2);
  EXPECT_GT(seg.lastFrame().segments_over_capacity, 0u);
  EXPECT_EQ(seg.stats().segments_over_capacity, seg.lastFrame().segments_over_capacity);
}

}  // namespace
}  // namespace snbv
