#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <map>
#include <random>

#include "frame_fixture.hpp"
#include "snbv/perception/semantic_labeler.hpp"

namespace snbv {
namespace {

using testing::Detection;
using testing::Frame;
using testing::Rig;
using testing::Scene;

const ClassId kChair = *classId("chair");
const ClassId kCouch = *classId("couch");
const ClassId kPerson = *classId("person");

/// Two boxes side by side with a gap (the wall shows between them).
Scene twoBoxes() {
  Scene s = testing::roomScene();
  s.boxes.push_back({{1.8, -0.9, 0.0}, {2.2, -0.2, 0.7}, testing::kBoxA});
  s.boxes.push_back({{1.8, 0.2, 0.0}, {2.2, 0.9, 0.7}, testing::kBoxB});
  return s;
}

Eigen::Isometry3d highPose() {
  return testing::lookAt({0, 0, 1.8}, {3, 0, 0.3});
}

/// The masks of most tests: box A a chair, box B a couch.
std::vector<Detection> chairAndCouch() {
  return {{testing::kBoxA, kChair}, {testing::kBoxB, kCouch}};
}

/// The common set-up: the frame of twoBoxes() seen from highPose() with `detections`, and
/// the rig's labeller and output frame (tests bind them: `auto& [f, labeler, out] = s;`).
struct TwoBoxesSetup {
  explicit TwoBoxesSetup(const Rig& rig, const std::vector<Detection>& detections = chairAndCouch())
      : f(testing::renderFrame(twoBoxes(), rig, highPose(), detections)),
        labeler(rig.config),
        out(rig.config.camera.depth_width_px, rig.config.camera.depth_height_px) {
    f.bind();
  }
  Frame f;
  SemanticLabeler labeler;
  LabelFrame out;
};

/// Per object: the label it received on most of its pixels that were seen by RGB.
struct ObjectLabel {
  std::uint16_t instance = kNotSeenByRgb;
  ClassId class_id = kBackgroundClass;
  double share = 0.0;  // of the object's RGB-seen, labelled-or-background pixels
  int pixels = 0;
};

ObjectLabel labelOf(const LabelFrame& out, const Frame& f, int object) {
  std::map<std::uint16_t, int> hist;
  int total = 0;
  const LabelImage view = out.view();
  for (std::size_t i = 0; i < f.depth_object.size(); ++i) {
    if (f.depth_object[i] != object || view.instance[i] == kNotSeenByRgb) continue;
    ++hist[view.instance[i]];
    ++total;
  }
  ObjectLabel r;
  r.pixels = total;
  int best = 0;
  for (const auto& [id, n] : hist) {
    if (n > best) {
      best = n;
      r.instance = id;
    }
  }
  if (total > 0) r.share = static_cast<double>(best) / total;
  for (std::size_t i = 0; i < f.depth_object.size(); ++i) {
    if (f.depth_object[i] == object && view.instance[i] == r.instance) {
      r.class_id = view.class_id[i];
      break;
    }
  }
  return r;
}

/// What the labelled map would predict at each depth pixel of `f`: the global id the
/// object there was given earlier (stands in for ray casting the labelled TSDF).
std::vector<std::uint16_t> predictFromMap(const Frame& f, const std::map<int, std::uint16_t>& object_to_id) {
  std::vector<std::uint16_t> p(f.depth_object.size(), kNoInstance);
  for (std::size_t i = 0; i < p.size(); ++i) {
    const auto it = object_to_id.find(f.depth_object[i]);
    if (it != object_to_id.end()) p[i] = it->second;
  }
  return p;
}

TEST(SemanticLabeler, TwoObjectsSideBySideGetTheirOwnInstancesAndClasses) {
  Rig rig;
  TwoBoxesSetup s(rig);
  auto& [f, labeler, out] = s;
  ASSERT_TRUE(labeler.label(f.image, f.masks, nullptr, out).isOk());

  const ObjectLabel a = labelOf(out, f, testing::kBoxA);
  const ObjectLabel b = labelOf(out, f, testing::kBoxB);
  const ObjectLabel wall = labelOf(out, f, testing::kWall);
  const ObjectLabel floor = labelOf(out, f, testing::kFloor);
  EXPECT_GT(a.pixels, 300);
  EXPECT_GT(b.pixels, 300);
  EXPECT_NE(a.instance, kNoInstance);
  EXPECT_NE(b.instance, kNoInstance);
  EXPECT_NE(a.instance, b.instance);
  EXPECT_EQ(a.class_id, kChair);
  EXPECT_EQ(b.class_id, kCouch);
  EXPECT_GE(a.share, 0.97);
  EXPECT_GE(b.share, 0.97);
  EXPECT_EQ(wall.instance, kNoInstance);
  EXPECT_EQ(floor.instance, kNoInstance);
  EXPECT_GE(wall.share, 0.99);
  EXPECT_EQ(labeler.instances().size(), 2);
  EXPECT_EQ(labeler.lastFrame().instances_created, 2);
  EXPECT_EQ(labeler.instances().classOf(a.instance), kChair);
  EXPECT_EQ(labeler.maskInstance(0), a.instance);
  EXPECT_EQ(labeler.maskInstance(1), b.instance);
}

TEST(SemanticLabeler, SegmentBoundaryWinsOverABleedingOrErodedMask) {
  Rig rig;
  Scene scene = testing::roomScene();
  scene.boxes.push_back({{1.8, -0.35, 0.0}, {2.3, 0.35, 0.7}, testing::kBoxA});
  for (const int grow_px : {4, -3}) {
    Frame f = testing::renderFrame(scene, rig, highPose(), {{testing::kBoxA, kPerson}});
    testing::reshapeMask(f.mask_index, rig.rgb_k.width_px, rig.rgb_k.height_px, 0, grow_px);
    f.bind();
    SemanticLabeler labeler(rig.config);
    LabelFrame out(rig.config.camera.depth_width_px, rig.config.camera.depth_height_px);
    ASSERT_TRUE(labeler.label(f.image, f.masks, nullptr, out).isOk());
    const std::uint16_t id = labeler.maskInstance(0);
    ASSERT_NE(id, kNoInstance) << grow_px;

    // Count depth pixels whose own RGB mask pixel disagrees with the object they show,
    // to be sure the case under test occurs; every one must follow its segment.
    const LabelImage view = out.view();
    int bled_onto_background = 0;
    int object_outside_mask = 0;
    int wrong = 0;
    const PinholeIntrinsics& kd = rig.depth_k;
    const PinholeIntrinsics& kr = rig.rgb_k;
    for (int v = 0; v < kd.height_px; ++v) {
      for (int u = 0; u < kd.width_px; ++u) {
        const std::size_t i = static_cast<std::size_t>(v * kd.width_px + u);
        if (view.instance[i] == kNotSeenByRgb) continue;
        // Same optical centre and axis: the RGB pixel follows from the ray direction.
        const double x = (u - kd.cx_px) / kd.fx_px;
        const double y = (v - kd.cy_px) / kd.fy_px;
        const int ur = static_cast<int>(std::floor(kr.fx_px * x + kr.cx_px + 0.5));
        const int vr = static_cast<int>(std::floor(kr.fy_px * y + kr.cy_px + 0.5));
        const bool under_mask = f.mask_index[static_cast<std::size_t>(vr * kr.width_px + ur)] == 0;
        const bool is_box = f.depth_object[i] == testing::kBoxA;
        bled_onto_background += (under_mask && !is_box) ? 1 : 0;
        object_outside_mask += (!under_mask && is_box) ? 1 : 0;
        // Allow the one-pixel seam where growth decides between touching segments.
        const std::uint16_t expected = is_box ? id : kNoInstance;
        wrong += view.instance[i] != expected ? 1 : 0;
      }
    }
    if (grow_px > 0) {
      EXPECT_GT(bled_onto_background, 100) << "the mask must bleed for this test";
    } else {
      EXPECT_GT(object_outside_mask, 50) << "the mask must be eroded for this test";
    }
    const ObjectLabel box = labelOf(out, f, testing::kBoxA);
    EXPECT_LE(wrong, box.pixels / 50) << grow_px;  // ≤ 2 % on the box's seam rows
    EXPECT_GE(box.share, 0.97) << grow_px;
    EXPECT_GE(labelOf(out, f, testing::kWall).share, 0.99) << grow_px;
    EXPECT_EQ(labelOf(out, f, testing::kWall).instance, kNoInstance) << grow_px;
  }
}

TEST(SemanticLabeler, NarrowerRgbFrustumLeavesANotSeenBorder) {
  Rig rig;
  const Scene scene = testing::roomScene(false);
  Frame f = testing::renderFrame(scene, rig, testing::lookAt({0, 0, 1.2}, {3, 0, 1.2}),
                                 {{testing::kWall, *classId("tv")}});
  SemanticLabeler labeler(rig.config);
  LabelFrame out(rig.config.camera.depth_width_px, rig.config.camera.depth_height_px);
  ASSERT_TRUE(labeler.label(f.image, f.masks, nullptr, out).isOk());
  const std::uint16_t id = labeler.maskInstance(0);
  ASSERT_NE(id, kNoInstance);
  // A depth pixel is inside the RGB image when its ray's RGB pixel lies in [−0.5, w−0.5).
  const PinholeIntrinsics& kd = rig.depth_k;
  const PinholeIntrinsics& kr = rig.rgb_k;
  int inside = 0;
  int outside = 0;
  int mismatches = 0;
  for (int v = 0; v < kd.height_px; ++v) {
    for (int u = 0; u < kd.width_px; ++u) {
      const double ur = kr.fx_px * (u - kd.cx_px) / kd.fx_px + kr.cx_px;
      const double vr = kr.fy_px * (v - kd.cy_px) / kd.fy_px + kr.cy_px;
      const bool in = ur >= -0.5 && ur < kr.width_px - 0.5 && vr >= -0.5 && vr < kr.height_px - 0.5;
      const std::uint16_t got = out.instanceAt(u, v);
      mismatches += (in ? got != id : got != kNotSeenByRgb) ? 1 : 0;
      inside += in ? 1 : 0;
      outside += in ? 0 : 1;
      if (!in) {
        EXPECT_EQ(out.classAt(u, v), kBackgroundClass);
      }
    }
  }
  EXPECT_EQ(mismatches, 0);
  // 68°×42° inside 87°×58°: tan(34°)/tan(43.5°) · tan(21°)/tan(29°) ≈ 0.49 of the image.
  const double seen = static_cast<double>(inside) / (inside + outside);
  EXPECT_NEAR(seen, 0.49, 0.02);
  EXPECT_EQ(labeler.lastFrame().not_seen_by_rgb_px, static_cast<std::uint32_t>(outside));
}

TEST(SemanticLabeler, RgbCameraOffsetIsHonoured) {
  // RGB camera 5 cm to the right of the depth camera (x of C): the labels move with it.
  Rig rig;
  rig.T_C_RGB.translation() = Eigen::Vector3d(0.05, 0.0, 0.0);
  TwoBoxesSetup s(rig);
  auto& [f, labeler, out] = s;
  ASSERT_TRUE(labeler.label(f.image, f.masks, nullptr, out).isOk());
  EXPECT_EQ(labelOf(out, f, testing::kBoxA).class_id, kChair);
  EXPECT_EQ(labelOf(out, f, testing::kBoxB).class_id, kCouch);
  EXPECT_GE(labelOf(out, f, testing::kBoxA).share, 0.97);
}

TEST(SemanticLabeler, InstanceIdsStayStableAcrossFramesWithAMovedCamera) {
  Rig rig;
  const Scene scene = twoBoxes();
  SemanticLabeler labeler(rig.config);
  LabelFrame out(rig.config.camera.depth_width_px, rig.config.camera.depth_height_px);
  Frame f1 = testing::renderFrame(scene, rig, highPose(), chairAndCouch());
  ASSERT_TRUE(labeler.label(f1.image, f1.masks, nullptr, out).isOk());
  const std::uint16_t id_a = labelOf(out, f1, testing::kBoxA).instance;
  const std::uint16_t id_b = labelOf(out, f1, testing::kBoxB).instance;
  ASSERT_NE(id_a, id_b);

  // The camera moves 0.4 m sideways and turns; the detector lists the masks the other
  // way round. The map predicts, per pixel, the ids fused from frame 1.
  const Eigen::Isometry3d pose2 = testing::lookAt({0.3, 0.4, 1.6}, {3.0, -0.2, 0.3});
  Frame f2 = testing::renderFrame(scene, rig, pose2, {{testing::kBoxB, kCouch}, {testing::kBoxA, kChair}});
  const std::vector<std::uint16_t> predicted =
      predictFromMap(f2, {{testing::kBoxA, id_a}, {testing::kBoxB, id_b}});
  ASSERT_TRUE(labeler.label(f2.image, f2.masks, predicted.data(), out).isOk());
  EXPECT_EQ(labelOf(out, f2, testing::kBoxA).instance, id_a);
  EXPECT_EQ(labelOf(out, f2, testing::kBoxB).instance, id_b);
  EXPECT_EQ(labeler.maskInstance(0), id_b);
  EXPECT_EQ(labeler.maskInstance(1), id_a);
  EXPECT_EQ(labeler.lastFrame().instances_continued, 2);
  EXPECT_EQ(labeler.lastFrame().instances_created, 0);
  EXPECT_EQ(labeler.instances().size(), 2);
  EXPECT_EQ(labeler.instances().totalVotes(id_a), 2u);

  // Without a prediction nothing links the frames: new ids.
  ASSERT_TRUE(labeler.label(f2.image, f2.masks, nullptr, out).isOk());
  EXPECT_EQ(labeler.lastFrame().instances_created, 2);
  EXPECT_EQ(labeler.instances().size(), 4);
}

TEST(SemanticLabeler, IdsAndClassesHoldOverANoisySequenceWithDetectorErrors) {
  // Ten frames along an arc with RealSense-like depth noise (σ = 1 mm · z²); the detector
  // misses box B in frame 3 and calls box A a couch in frame 6. The map prediction is
  // what fusing the earlier frames would give: each object's first id.
  Rig rig;
  const Scene scene = twoBoxes();
  SemanticLabeler labeler(rig.config);
  LabelFrame out(rig.config.camera.depth_width_px, rig.config.camera.depth_height_px);
  std::mt19937 rng(11);
  std::normal_distribution<float> noise(0.0f, 1.0f);
  std::map<int, std::uint16_t> ids;
  for (int k = 0; k < 10; ++k) {
    const double a = -0.4 + 0.08 * k;
    const Eigen::Vector3d eye(-0.3 + 0.3 * std::sin(a), 1.2 * std::sin(a), 1.7);
    std::vector<Detection> detections = {{testing::kBoxA, k == 6 ? kCouch : kChair}};
    if (k != 3) detections.push_back({testing::kBoxB, kCouch});
    Frame f = testing::renderFrame(scene, rig, testing::lookAt(eye, {3.0, 0.0, 0.3}), detections);
    for (float& z : f.depth) z += 0.001f * z * z * noise(rng);
    const auto predicted = predictFromMap(f, ids);
    ASSERT_TRUE(labeler.label(f.image, f.masks, k == 0 ? nullptr : predicted.data(), out).isOk()) << k;
    const ObjectLabel a_label = labelOf(out, f, testing::kBoxA);
    const ObjectLabel b_label = labelOf(out, f, testing::kBoxB);
    if (k == 0) {
      ids[testing::kBoxA] = a_label.instance;
      ids[testing::kBoxB] = b_label.instance;
    }
    EXPECT_EQ(a_label.instance, ids[testing::kBoxA]) << k;
    EXPECT_EQ(a_label.class_id, kChair) << k;  // one couch vote never outweighs the chairs
    EXPECT_GE(a_label.share, 0.9) << k;
    if (k == 3) {
      EXPECT_EQ(b_label.instance, kNoInstance) << k;  // missed: background this frame
    } else {
      EXPECT_EQ(b_label.instance, ids[testing::kBoxB]) << k;
      EXPECT_EQ(b_label.class_id, kCouch) << k;
    }
  }
  EXPECT_EQ(labeler.instances().size(), 2);
  EXPECT_EQ(labeler.instances().votes(ids[testing::kBoxA], kCouch), 1u);
  EXPECT_EQ(labeler.instances().totalVotes(ids[testing::kBoxB]), 9u);
}

TEST(SemanticLabeler, ConflictingPredictionsGiveEachInstanceToOneMaskOnly) {
  // The map (wrongly) predicts the same instance under both boxes: the mask with more
  // overlap continues it, the other creates a new instance.
  Rig rig;
  const Scene scene = twoBoxes();
  SemanticLabeler labeler(rig.config);
  LabelFrame out(rig.config.camera.depth_width_px, rig.config.camera.depth_height_px);
  Frame f1 = testing::renderFrame(scene, rig, highPose(), {{testing::kBoxA, kChair}});
  ASSERT_TRUE(labeler.label(f1.image, f1.masks, nullptr, out).isOk());
  const std::uint16_t id = labeler.maskInstance(0);
  ASSERT_NE(id, kNoInstance);
  Frame f2 =
      testing::renderFrame(scene, rig, highPose(), {{testing::kBoxA, kChair}, {testing::kBoxB, kChair}});
  const auto predicted = predictFromMap(f2, {{testing::kBoxA, id}, {testing::kBoxB, id}});
  ASSERT_TRUE(labeler.label(f2.image, f2.masks, predicted.data(), out).isOk());
  EXPECT_EQ(labeler.lastFrame().instances_continued, 1);
  EXPECT_EQ(labeler.lastFrame().instances_created, 1);
  EXPECT_NE(labeler.maskInstance(0), labeler.maskInstance(1));
}

TEST(SemanticLabeler, ClassFlipsOnlyWhenAnotherClassHasTheMajority) {
  Rig rig;
  const Scene scene = twoBoxes();
  SemanticLabeler labeler(rig.config);
  LabelFrame out(rig.config.camera.depth_width_px, rig.config.camera.depth_height_px);
  std::uint16_t id = kNoInstance;
  const ClassId sequence[] = {kChair, kCouch, kCouch, kChair, kChair};
  const ClassId expected[] = {kChair, kChair, kCouch, kCouch, kChair};
  for (std::size_t k = 0; k < std::size(sequence); ++k) {
    Frame f = testing::renderFrame(scene, rig, highPose(), {{testing::kBoxA, sequence[k]}});
    const auto predicted = predictFromMap(f, {{testing::kBoxA, id}});
    ASSERT_TRUE(labeler.label(f.image, f.masks, id == kNoInstance ? nullptr : predicted.data(), out).isOk());
    if (k == 0) id = labeler.maskInstance(0);
    ASSERT_EQ(labeler.maskInstance(0), id) << k;
    EXPECT_EQ(labeler.instances().classOf(id), expected[k]) << k;
    EXPECT_EQ(labelOf(out, f, testing::kBoxA).class_id, expected[k]) << k;
  }
  EXPECT_EQ(labeler.instances().votes(id, kChair), 3u);
  EXPECT_EQ(labeler.instances().votes(id, kCouch), 2u);
  EXPECT_EQ(labeler.instances().stats().class_flips, 2u);
}

TEST(SemanticLabeler, UnknownClassesAndBadScoresMapToBackgroundAndAreCounted) {
  Rig rig;
  TwoBoxesSetup s(rig, {{testing::kBoxA, static_cast<ClassId>(200)},
                        {testing::kBoxB, kCouch, std::numeric_limits<float>::quiet_NaN()},
                        {testing::kWall, kChair, 0.2f},     // below min_mask_score
                        {testing::kFloor, kChair, 1.5f}});  // outside [0, 1]
  auto& [f, labeler, out] = s;
  ASSERT_TRUE(labeler.label(f.image, f.masks, nullptr, out).isOk());
  EXPECT_EQ(labeler.lastFrame().masks_unknown_class, 1);
  EXPECT_EQ(labeler.lastFrame().masks_bad_score, 2);
  EXPECT_EQ(labeler.lastFrame().masks_low_score, 1);
  EXPECT_EQ(labeler.lastFrame().masks_usable, 0);
  EXPECT_EQ(labeler.stats().masks_unknown_class, 1u);
  EXPECT_EQ(labeler.instances().size(), 0);
  for (const int object : {testing::kBoxA, testing::kBoxB, testing::kWall, testing::kFloor}) {
    const ObjectLabel l = labelOf(out, f, object);
    EXPECT_EQ(l.instance, kNoInstance) << object;
    EXPECT_EQ(l.class_id, kBackgroundClass) << object;
  }
}

TEST(SemanticLabeler, MaskIndicesBeyondMaskCountAreCountedAndIgnored) {
  Rig rig;
  TwoBoxesSetup s(rig);
  auto& [f, labeler, out] = s;
  f.masks.mask_count = 1;  // box B's pixels now carry an index the frame does not define
  ASSERT_TRUE(labeler.label(f.image, f.masks, nullptr, out).isOk());
  EXPECT_GT(labeler.lastFrame().mask_px_bad_index, 100u);
  EXPECT_EQ(labelOf(out, f, testing::kBoxB).instance, kNoInstance);
  EXPECT_EQ(labelOf(out, f, testing::kBoxA).class_id, kChair);
}

TEST(SemanticLabeler, MasksOverNoDepthAreUnmatchedAndCounted) {
  Rig rig;
  TwoBoxesSetup s(rig, {{testing::kBoxA, kChair}});
  auto& [f, labeler, out] = s;
  for (std::size_t i = 0; i < f.depth.size(); ++i) {
    if (f.depth_object[i] == testing::kBoxA) f.depth[i] = std::numeric_limits<float>::quiet_NaN();
  }
  ASSERT_TRUE(labeler.label(f.image, f.masks, nullptr, out).isOk());
  EXPECT_EQ(labeler.lastFrame().masks_unmatched, 1);
  EXPECT_EQ(labeler.instances().size(), 0);
  const LabelImage view = out.view();
  for (std::size_t i = 0; i < f.depth.size(); ++i) {
    if (f.depth_object[i] == testing::kBoxA) {
      ASSERT_EQ(view.instance[i], kNotSeenByRgb) << i;
    }
  }
}

TEST(SemanticLabeler, FullInstanceTableIsCountedAndLeavesBackground) {
  Rig rig;
  rig.config.association.instance_capacity = 1;
  TwoBoxesSetup s(rig);
  auto& [f, labeler, out] = s;
  ASSERT_TRUE(labeler.label(f.image, f.masks, nullptr, out).isOk());
  EXPECT_EQ(labeler.instances().size(), 1);
  EXPECT_EQ(labeler.lastFrame().instance_table_full, 1);
  EXPECT_EQ(labeler.stats().instance_table_full, 1u);
  EXPECT_EQ(labeler.instances().stats().exhausted, 1u);
  EXPECT_EQ(labelOf(out, f, testing::kBoxA).class_id, kChair);
  EXPECT_EQ(labelOf(out, f, testing::kBoxB).instance, kNoInstance);
}

TEST(SemanticLabeler, BadInputIsRejectedBeforeAnythingChanges) {
  Rig rig;
  TwoBoxesSetup s(rig);
  auto& [f, labeler, out] = s;
  ASSERT_TRUE(labeler.label(f.image, f.masks, nullptr, out).isOk());
  const std::vector<std::uint16_t> instances(out.instance(), out.instance() + f.depth.size());
  const std::vector<ClassId> classes(out.classId(), out.classId() + f.depth.size());
  const LabelFrameStats last = labeler.lastFrame();
  const int table_size = labeler.instances().size();

  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  auto expectRejected = [&](const DepthImage& d, const InstanceMasks& m, LabelFrame& o, const char* what) {
    EXPECT_EQ(labeler.label(d, m, nullptr, o).code(), StatusCode::kInvalidArgument) << what;
  };
  {
    DepthImage d = f.image;
    d.intrinsics.width_px = 100;
    expectRejected(d, f.masks, out, "wrong width");
    d = f.image;
    d.intrinsics.height_px = 480;
    expectRejected(d, f.masks, out, "wrong height");
    d = f.image;
    d.intrinsics.cx_px = kNaN;
    expectRejected(d, f.masks, out, "NaN centre");
    d = f.image;
    d.depth_m = nullptr;
    expectRejected(d, f.masks, out, "no data");
  }
  {
    DepthImage d = f.image;
    d.T_W_C.linear()(1, 1) = kNaN;
    expectRejected(d, f.masks, out, "NaN rotation");
    d = f.image;
    d.T_W_C.linear() *= 1.01;  // not unit
    expectRejected(d, f.masks, out, "scaled rotation");
    d = f.image;
    d.T_W_C.linear().col(0) = -d.T_W_C.linear().col(0);  // a reflection, det −1
    expectRejected(d, f.masks, out, "reflection");
    d = f.image;
    d.T_W_C.translation().x() = std::numeric_limits<double>::infinity();
    expectRejected(d, f.masks, out, "infinite translation");
    InstanceMasks m = f.masks;
    m.T_C_RGB.linear()(0, 2) = 0.3;
    expectRejected(f.image, m, out, "skewed T_C_RGB");
  }
  {
    InstanceMasks m = f.masks;
    m.mask_count = InstanceMasks::kMaxMasks + 1;
    expectRejected(f.image, m, out, "too many masks");
    m = f.masks;
    m.mask_count = -1;
    expectRejected(f.image, m, out, "negative mask count");
    m = f.masks;
    m.mask_index = nullptr;
    expectRejected(f.image, m, out, "no mask data");
    m = f.masks;
    m.intrinsics.fx_px = 0.0;
    expectRejected(f.image, m, out, "zero RGB focal length");
    m = f.masks;
    m.intrinsics.width_px = 0;
    expectRejected(f.image, m, out, "empty RGB image");
  }
  {
    InstanceMasks m = f.masks;
    m.stamp = f.image.stamp + fromSeconds(0.2);  // an RGB frame from another moment
    expectRejected(f.image, m, out, "stamp skew");
  }
  LabelFrame small(10, 10);
  expectRejected(f.image, f.masks, small, "wrong output size");

  EXPECT_EQ(labeler.stats().rejected_depth, 4u);
  EXPECT_EQ(labeler.stats().rejected_pose, 5u);
  EXPECT_EQ(labeler.stats().rejected_masks, 5u);
  EXPECT_EQ(labeler.stats().rejected_stamp, 1u);
  EXPECT_EQ(labeler.stats().rejected_output, 1u);
  EXPECT_EQ(labeler.stats().frames, 1u);
  EXPECT_EQ(labeler.segmenter().stats().frames, 1u);  // the segmenter was never run
  EXPECT_EQ(labeler.instances().size(), table_size);
  EXPECT_EQ(labeler.lastFrame().labelled_px, last.labelled_px);
  EXPECT_TRUE(std::equal(instances.begin(), instances.end(), out.instance()));
  EXPECT_TRUE(std::equal(classes.begin(), classes.end(), out.classId()));
}

}  // namespace
}  // namespace snbv
