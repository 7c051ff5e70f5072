// Heap use per frame after warm-up. Our own code allocates nothing; OpenCV's
// connectedComponents allocates its union-find table inside every call. Measured here
// over all threads, and bounded so a change is noticed.

#include <gtest/gtest.h>

#include <cstdio>

#include "frame_fixture.hpp"
#include "snbv/perception/semantic_labeler.hpp"
#include "snbv/testing/allocation_counter.hpp"

namespace snbv {
namespace {

using snbv::testing::AllocationCounter;
using snbv::testing::CountScope;

struct Measured {
  double allocations_per_frame;
  double bytes_per_frame;
  double this_thread_per_frame;
};

Measured measure(const char* label) {
  testing::Rig rig(424, 240, 320, 192);
  testing::Scene scene = testing::roomScene();
  scene.boxes.push_back({{1.8, -0.9, 0.0}, {2.2, -0.2, 0.7}, testing::kBoxA});
  scene.boxes.push_back({{1.8, 0.2, 0.0}, {2.2, 0.9, 0.7}, testing::kBoxB});
  const ClassId chair = *classId("chair");
  const testing::Frame f1 = testing::renderFrame(scene, rig, testing::lookAt({0, 0, 1.8}, {3, 0, 0.3}),
                                                 {{testing::kBoxA, chair}, {testing::kBoxB, chair}});
  const testing::Frame f2 = testing::renderFrame(scene, rig, testing::lookAt({0.2, 0.3, 1.6}, {3, -0.2, 0.3}),
                                                 {{testing::kBoxB, chair}, {testing::kBoxA, chair}});
  std::vector<std::uint16_t> predicted(f2.depth.size(), kNoInstance);

  SemanticLabeler labeler(rig.config);
  LabelFrame out(rig.config.camera.depth_width_px, rig.config.camera.depth_height_px);
  bool ok = labeler.label(f1.image, f1.masks, nullptr, out).isOk();  // warm-up
  for (std::size_t i = 0; i < predicted.size(); ++i) {
    predicted[i] = f2.depth_object[i] == testing::kBoxA ? labeler.maskInstance(0) : kNoInstance;
  }
  ok = labeler.label(f2.image, f2.masks, predicted.data(), out).isOk() && ok;

  constexpr int kFrames = 10;
  AllocationCounter all(CountScope::kAllThreads);
  AllocationCounter mine(CountScope::kThisThread);
  for (int k = 0; k < kFrames; ++k) {
    const testing::Frame& f = (k % 2 == 0) ? f1 : f2;
    ok = labeler.label(f.image, f.masks, (k % 2 == 0) ? nullptr : predicted.data(), out).isOk() && ok;
  }
  const Measured m{static_cast<double>(all.count()) / kFrames, static_cast<double>(all.bytes()) / kFrames,
                   static_cast<double>(mine.count()) / kFrames};
  EXPECT_TRUE(ok);
  EXPECT_GT(labeler.lastFrame().labelled_px, 0u);
  std::printf(
      "perception (%s): %.1f heap allocations (%.1f on the calling thread), %.0f bytes per "
      "424x240 frame, all inside OpenCV's connectedComponents\n",
      label, m.allocations_per_frame, m.this_thread_per_frame, m.bytes_per_frame);
  return m;
}

// OpenCV's connected components allocates its label-equivalence table (≈ 2 bytes per
// pixel) and a few small blocks per call; everything else in the labeler is preallocated. Bounded here so a
// change in either is noticed.
constexpr double kMaxAllocationsPerFrame = 8.0;
constexpr double kMaxBytesPerFrame = 424.0 * 240.0 * 4.0;

TEST(PerceptionAllocations, PerFrameHeapUseIsBoundedWithOpenCvsDefaultThreads) {
  ASSERT_TRUE(snbv::testing::countingActive());
  const Measured m = measure("OpenCV default threads");
  RecordProperty("allocations_per_frame", std::to_string(m.allocations_per_frame));
  RecordProperty("bytes_per_frame", std::to_string(m.bytes_per_frame));
  EXPECT_LE(m.allocations_per_frame, kMaxAllocationsPerFrame);
  EXPECT_LE(m.bytes_per_frame, kMaxBytesPerFrame);
}

TEST(PerceptionAllocations, WithOneOpenCvThreadEverythingStaysOnTheCallingThread) {
  ASSERT_TRUE(snbv::testing::countingActive());
  const int previous = setOpenCvThreads(1);
  const Measured m = measure("OpenCV pinned to the caller");
  setOpenCvThreads(previous);
  EXPECT_LE(m.allocations_per_frame, kMaxAllocationsPerFrame);
  EXPECT_LE(m.bytes_per_frame, kMaxBytesPerFrame);
  EXPECT_EQ(m.this_thread_per_frame, m.allocations_per_frame);  // no worker thread took part
}

}  // namespace
}  // namespace snbv
