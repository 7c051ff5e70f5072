#include "snbv/sim_hil/camera.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "snbv/config/loader.hpp"
#include "snbv/sim_hil/ground_truth.hpp"
#include "snbv/sim_hil/scene_schema.hpp"
#include "snbv/testing/allocation_counter.hpp"

namespace {

using snbv::sim::Scene;
using snbv::sim::SimCamera;
using snbv::sim::SimCameraConfig;
using snbv::sim::SimFrame;

const std::string kScenes = std::string(SNBV_SOURCE_DIR) + "/config/scenes";

Scene sceneFrom(const std::string& yaml) {
  auto cfg = snbv::config::loadText(yaml, "t.yaml", snbv::sim::sceneSchema());
  EXPECT_TRUE(cfg) << (cfg ? "" : cfg.error().message());
  auto s = snbv::sim::buildScene(cfg.value(), ".");
  EXPECT_TRUE(s) << (s ? "" : s.error());
  return std::move(s).value();
}

// An optical frame at p_W looking along +x of W (camera y down = −z of W).
Eigen::Isometry3d lookingEast(const Eigen::Vector3d& p_W) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = p_W;
  return T * snbv::sim::cameraMount(Eigen::Vector3d::Zero(), 0.0);
}

SimCameraConfig cleanConfig() {
  SimCameraConfig c;
  c.noise.depth = snbv::sim::DepthNoise::kNone;
  c.noise.segmentation = snbv::sim::SegmentationNoise::kClean;
  return c;
}

const char* kEmptyRoom = "name: empty\nroom: {size_m: [10, 10, 3]}\nstart: {position_m: [5, 5, 1.5]}\n";

}  // namespace

TEST(SimCamera, WallAtTwoMetresIsExactWithoutNoise) {
  const Scene scene = sceneFrom(kEmptyRoom);
  auto cam = SimCamera::create(scene, cleanConfig());
  ASSERT_TRUE(cam) << cam.error();
  SimFrame f = cam.value()->makeFrame();
  ASSERT_TRUE(cam.value()->render(lookingEast({8.0, 5.0, 1.5}), snbv::TimePoint{}, f).isOk());
  double max_err = 0.0;
  for (const float d : f.depth_m) max_err = std::max(max_err, std::abs(static_cast<double>(d) - 2.0));
  EXPECT_LT(max_err, 2e-6);  // float ray casting of a plane 10 m from the origin
  EXPECT_EQ(scene.objects[f.depth_object[f.depth_object.size() / 2] - 1u].name, "wall_east");
}

TEST(SimCamera, BoxCornerDepthMatchesAnalyticRayCast) {
  // A 1 m cube turned 45° about z and tilted so a corner points at the camera.
  const Scene scene =
      sceneFrom(std::string(kEmptyRoom) +
                "objects:\n  - {name: cube, class: suitcase, instance_id: 1, position_m: [6, 5, 1.5],"
                " rpy_deg: [35.26, 0, 45], parts: [{shape: box, size_m: [1, 1, 1]}]}\n");
  auto cam = SimCamera::create(scene, cleanConfig());
  ASSERT_TRUE(cam);
  SimFrame f = cam.value()->makeFrame();
  const Eigen::Isometry3d T_W_C = lookingEast({3.5, 5.0, 1.5});
  ASSERT_TRUE(cam.value()->render(T_W_C, snbv::TimePoint{}, f).isOk());
  const snbv::sim::ScenePrimitive& cube = scene.primitives.back();
  const Eigen::Isometry3d T_P_C = cube.T_W_P.inverse() * T_W_C;
  const auto& k = cam.value()->depthIntrinsics();
  int compared = 0, disagree = 0;
  double max_err = 0.0;
  for (int v = 0; v < k.height_px; ++v) {
    for (int u = 0; u < k.width_px; ++u) {
      // Slab intersection in the cube's frame, in double.
      const Eigen::Vector3d d_C((u - k.cx_px) / k.fx_px, (v - k.cy_px) / k.fy_px, 1.0);
      const Eigen::Vector3d o = T_P_C.translation(), d = T_P_C.linear() * d_C;
      double t0 = 0.0, t1 = 1e9;
      for (int a = 0; a < 3; ++a) {
        const double ta = (-0.5 - o[a]) / d[a], tb = (0.5 - o[a]) / d[a];
        t0 = std::max(t0, std::min(ta, tb));
        t1 = std::min(t1, std::max(ta, tb));
      }
      const bool hit = t0 <= t1;
      const std::size_t i = static_cast<std::size_t>(v * k.width_px + u);
      const bool sim_hit = f.depth_object[i] == scene.objects.size();  // the cube is the last object
      if (hit != sim_hit) {
        ++disagree;  // only on the silhouette, within float precision
        continue;
      }
      if (!hit) continue;
      ++compared;
      max_err = std::max(max_err, std::abs(f.depth_m[i] - t0));  // t along d_C (z = 1) is z-depth
    }
  }
  EXPECT_GT(compared, 20000);
  EXPECT_LT(disagree, 10);
  EXPECT_LT(max_err, 1e-5);
  // The nearest reading is the nearest corner, to within a pixel's footprint.
  double corner = 1e9;
  for (int c = 0; c < 8; ++c) {
    const Eigen::Vector3d p_W =
        cube.T_W_P * Eigen::Vector3d(c & 1 ? 0.5 : -0.5, c & 2 ? 0.5 : -0.5, c & 4 ? 0.5 : -0.5);
    corner = std::min(corner, p_W.x() - 3.5);
  }
  float nearest = 1e9f;
  for (const float d : f.depth_m) nearest = d > 0.0f ? std::min(nearest, d) : nearest;
  EXPECT_NEAR(nearest, corner, 1e-2);
}

TEST(SimCamera, DepthNoiseStatisticsMatchTheirParameters) {
  const Scene scene = sceneFrom(kEmptyRoom);
  SimCameraConfig c = cleanConfig();
  c.noise.depth = snbv::sim::DepthNoise::kRealSense;
  c.depth_noise.dropout_probability = 0.0;
  for (const double z : {1.0, 2.0, 4.0}) {
    auto cam = SimCamera::create(scene, c);
    ASSERT_TRUE(cam);
    SimFrame f = cam.value()->makeFrame();
    // Frontal wall: incidence up to ~46°, below the grazing threshold, so no dropouts.
    ASSERT_TRUE(cam.value()->render(lookingEast({10.0 - z, 5.0, 1.5}), snbv::TimePoint{}, f).isOk());
    // Errors normalised by σ_z(z) = σ0 + k·z² of each pixel's true depth: mean 0, sd 1.
    double sum = 0, sum2 = 0;
    std::size_t n = 0, dropped = 0;
    const auto& k = cam.value()->depthIntrinsics();
    for (std::size_t i = 0; i < f.depth_m.size(); ++i) {
      if (f.depth_object[i] == 0 || scene.objects[f.depth_object[i] - 1u].name != "wall_east") continue;
      if (f.depth_m[i] == 0.0f) {
        ++dropped;
        continue;
      }
      const double zt = f.depth_true_m[i];
      const double sigma = c.depth_noise.sigma0_m + c.depth_noise.sigma_per_z2_1pm * zt * zt;
      const double e = (f.depth_m[i] - zt) / std::sqrt(sigma * sigma + 1e-6 / 12.0);  // plus quantisation
      sum += e;
      sum2 += e * e;
      ++n;
      // Quantised to the millimetre.
      EXPECT_NEAR(f.depth_m[i] * 1000.0, std::round(f.depth_m[i] * 1000.0), 1e-3) << i;
    }
    const double mean = sum / static_cast<double>(n);
    const double sd = std::sqrt(sum2 / static_cast<double>(n) - mean * mean);
    EXPECT_GT(n, 100000u) << z;
    EXPECT_EQ(dropped, 0u) << z;  // frontal, in range: no dropouts
    EXPECT_LT(std::abs(mean), 0.01) << z;
    EXPECT_NEAR(sd, 1.0, 0.02) << z;
    (void)k;
  }
}

TEST(SimCamera, DropoutsAtRandomAtGrazingAnglesAndBeyondRange) {
  const Scene scene = sceneFrom(kEmptyRoom);
  SimCameraConfig c = cleanConfig();
  c.noise.depth = snbv::sim::DepthNoise::kRealSense;
  c.depth_noise.dropout_probability = 0.05;
  auto cam = SimCamera::create(scene, c);
  ASSERT_TRUE(cam);
  SimFrame f = cam.value()->makeFrame();
  ASSERT_TRUE(cam.value()->render(lookingEast({8.0, 5.0, 1.5}), snbv::TimePoint{}, f).isOk());
  std::size_t dropped = 0;
  for (const float d : f.depth_m) dropped += d == 0.0f;
  const double rate = static_cast<double>(dropped) / static_cast<double>(f.depth_m.size());
  EXPECT_NEAR(rate, 0.05, 0.003);

  // Looking along the floor from 0.15 m above it: the floor is seen at grazing incidence.
  c.depth_noise.dropout_probability = 0.0;
  auto cam2 = SimCamera::create(scene, c);
  ASSERT_TRUE(cam2);
  SimFrame g = cam2.value()->makeFrame();
  ASSERT_TRUE(cam2.value()->render(lookingEast({1.0, 5.0, 0.15}), snbv::TimePoint{}, g).isOk());
  const auto k = cam2.value()->depthIntrinsics();  // a copy: cam2 is replaced below
  std::size_t steep = 0, steep_kept = 0, grazing = 0, grazing_kept = 0;
  for (int v = 0; v < k.height_px; ++v) {
    for (int u = 0; u < k.width_px; ++u) {
      const std::size_t i = static_cast<std::size_t>(v * k.width_px + u);
      if (scene.objects[g.depth_object[i] == 0 ? 0 : g.depth_object[i] - 1u].name != "floor" ||
          g.depth_object[i] == 0) {
        continue;
      }
      const Eigen::Vector3d d((u - k.cx_px) / k.fx_px, (v - k.cy_px) / k.fy_px, 1.0);
      const double incidence_deg =
          std::acos(std::abs(d.y()) / d.norm()) * 180.0 / 3.14159265358979;  // floor normal = −y_C
      if (incidence_deg < 69.0) {
        ++steep;
        steep_kept += g.depth_m[i] > 0.0f;
      } else if (incidence_deg > 86.5) {
        ++grazing;
        grazing_kept += g.depth_m[i] > 0.0f;
      }
    }
  }
  EXPECT_GT(steep, 1000u);
  EXPECT_GT(grazing, 1000u);
  EXPECT_EQ(steep_kept, steep);
  EXPECT_EQ(grazing_kept, 0u);

  // The wall 6 m away is seen by the default 10 m sensor (the mapper clears free space
  // along such readings), ...
  ASSERT_TRUE(cam2.value()->render(lookingEast({4.0, 5.0, 1.5}), snbv::TimePoint{}, g).isOk());
  std::size_t far_wall = 0;
  for (const std::uint16_t o : g.depth_object)
    far_wall += o != 0 && scene.objects[o - 1u].name == "wall_east";
  EXPECT_GT(far_wall, 1000u);
  // ... and beyond a 5 m sensor range there is no reading of it; floor and ceiling are
  // seen only up to 5 m.
  c.sensor_range_m = 5.0;
  c.label_range_m = 5.0;
  cam2 = SimCamera::create(scene, c);
  ASSERT_TRUE(cam2);
  ASSERT_TRUE(cam2.value()->render(lookingEast({4.0, 5.0, 1.5}), snbv::TimePoint{}, g).isOk());
  std::size_t wall = 0;
  double max_range = 0.0;
  for (int v = 0; v < k.height_px; ++v) {
    for (int u = 0; u < k.width_px; ++u) {
      const std::size_t i = static_cast<std::size_t>(v * k.width_px + u);
      if (g.depth_object[i] != 0) wall += scene.objects[g.depth_object[i] - 1u].name == "wall_east";
      const Eigen::Vector3d d((u - k.cx_px) / k.fx_px, (v - k.cy_px) / k.fy_px, 1.0);
      if (g.depth_m[i] > 0.0f) max_range = std::max(max_range, g.depth_true_m[i] * d.norm());
    }
  }
  EXPECT_EQ(wall, 0u);
  EXPECT_GT(max_range, 4.9);
  EXPECT_LE(max_range, 5.0 + 1e-5);
}

TEST(SimCamera, SameSeedSameFrameOtherSeedOtherNoise) {
  const Scene scene = sceneFrom(kEmptyRoom);
  SimCameraConfig c = cleanConfig();
  c.noise.depth = snbv::sim::DepthNoise::kRealSense;
  auto a = SimCamera::create(scene, c);
  c.seed = 2;
  auto b = SimCamera::create(scene, c);
  ASSERT_TRUE(a && b);
  SimFrame fa = a.value()->makeFrame(), fb = a.value()->makeFrame(), fc = b.value()->makeFrame();
  const auto T = lookingEast({7.0, 5.0, 1.5});
  ASSERT_TRUE(a.value()->render(T, snbv::TimePoint{}, fa).isOk());
  ASSERT_TRUE(a.value()->render(T, snbv::TimePoint{}, fb).isOk());
  ASSERT_TRUE(b.value()->render(T, snbv::TimePoint{}, fc).isOk());
  EXPECT_EQ(fa.depth_m, fb.depth_m);
  EXPECT_NE(fa.depth_m, fc.depth_m);
}

TEST(SimCamera, CleanMasksAreTheGroundTruthAndRenderingDoesNotAllocate) {
  const Scene scene =
      sceneFrom(std::string(kEmptyRoom) +
                "objects:\n"
                "  - {name: ball, class: sports ball, instance_id: 7, position_m: [7, 5.3, 1.5],"
                " parts: [{shape: sphere, radius_m: 0.3}]}\n"
                "  - {name: crate, class: background, position_m: [7, 4.5, 1.0],"
                " parts: [{shape: box, size_m: [0.5, 0.5, 0.5]}]}\n");
  auto cam = SimCamera::create(scene, cleanConfig());
  ASSERT_TRUE(cam);
  SimFrame f = cam.value()->makeFrame();
  ASSERT_TRUE(cam.value()->render(lookingEast({4.5, 5.0, 1.5}), snbv::TimePoint{}, f).isOk());
  snbv::testing::AllocationCounter heap;
  const snbv::Status again = cam.value()->render(lookingEast({4.5, 5.0, 1.5}), snbv::TimePoint{}, f);
  const auto allocations = heap.count();
  EXPECT_TRUE(again.isOk());
  EXPECT_EQ(allocations, 0u);
  {  // and with both noise models on
    snbv::sim::MissionConfig mission;
    mission.noise = {snbv::sim::DepthNoise::kRealSense, snbv::sim::SegmentationNoise::kRealistic};
    auto noisy = SimCamera::create(scene, snbv::sim::cameraConfigFor(mission, snbv::CameraConfig{}));
    ASSERT_TRUE(noisy);
    SimFrame nf = noisy.value()->makeFrame();
    ASSERT_TRUE(noisy.value()->render(lookingEast({4.5, 5.0, 1.5}), snbv::TimePoint{}, nf).isOk());
    snbv::testing::AllocationCounter heap2;
    nf.frame_index = 1;
    const snbv::Status s2 = noisy.value()->render(lookingEast({4.6, 5.0, 1.5}), snbv::TimePoint{}, nf);
    const auto allocations2 = heap2.count();
    EXPECT_TRUE(s2.isOk());
    EXPECT_EQ(allocations2, 0u);
  }
  ASSERT_EQ(f.masks.mask_count, 1);  // background objects get no mask
  EXPECT_EQ(f.masks.detections[0].class_id, snbv::classId("sports ball").value());
  EXPECT_EQ(f.masks.detections[0].score, 1.0f);
  EXPECT_EQ(f.mask_instance[0], 7);
  std::size_t ball_px = 0, mask_px = 0;
  for (std::size_t i = 0; i < f.rgb_object.size(); ++i) {
    const bool ball = f.rgb_object[i] != 0 && scene.objects[f.rgb_object[i] - 1u].instance_id == 7;
    ball_px += ball;
    mask_px += f.mask_index[i] == 0;
    EXPECT_EQ(ball, f.mask_index[i] == 0) << i;
  }
  EXPECT_GT(ball_px, 5000u);
  EXPECT_EQ(mask_px, ball_px);
}

TEST(SimCamera, SegmentationNoiseRatesMatchTheirParameters) {
  // A row of 40 balls, all in view.
  std::string yaml = std::string(kEmptyRoom) + "objects:\n";
  for (int i = 0; i < 40; ++i) {
    yaml += "  - {name: b" + std::to_string(i) +
            ", class: sports ball, instance_id: " + std::to_string(i + 1) + ", position_m: [7.5, " +
            std::to_string(4.55 + 0.1 * (i % 10)) + ", " + std::to_string(1.2 + 0.15 * (i / 10)) +
            "], parts: [{shape: sphere, radius_m: 0.04}]}\n";
  }
  const Scene scene = sceneFrom(yaml);
  SimCameraConfig c = cleanConfig();
  c.noise.segmentation = snbv::sim::SegmentationNoise::kRealistic;
  c.segmentation_noise.min_area_px = 1;
  auto cam = SimCamera::create(scene, c);
  ASSERT_TRUE(cam);
  SimFrame f = cam.value()->makeFrame();
  std::size_t visible = 0, detected = 0, flipped = 0;
  double score_sum = 0.0;
  for (std::uint64_t frame = 0; frame < 100; ++frame) {
    f.frame_index = frame;
    ASSERT_TRUE(cam.value()->render(lookingEast({5.5, 5.0, 1.5}), snbv::TimePoint{}, f).isOk());
    visible += 40;
    detected += static_cast<std::size_t>(f.masks.mask_count);
    for (int m = 0; m < f.masks.mask_count; ++m) {
      flipped += f.masks.detections[m].class_id != snbv::classId("sports ball").value();
      score_sum += f.masks.detections[m].score;
    }
  }
  const double miss = 1.0 - static_cast<double>(detected) / static_cast<double>(visible);
  EXPECT_NEAR(miss, c.segmentation_noise.miss_probability, 0.015);
  EXPECT_NEAR(static_cast<double>(flipped) / static_cast<double>(detected),
              c.segmentation_noise.flip_probability, 0.012);
  EXPECT_NEAR(score_sum / static_cast<double>(detected), c.segmentation_noise.score_mean, 0.01);
}

// The analytic room shell (camera inside the room) against every surface through the BVH:
// the same depth up to float rounding, the same objects and masks, on every shipped scene
// from poses all over the room, looking level, up and down.
TEST(SimCamera, AnalyticRoomShellGivesTheImageOfTheFullBvh) {
  for (const char* name : {"collapsed_room", "kitchen_dining", "warehouse_aisles", "apartment_rooms"}) {
    auto scene = snbv::sim::loadScene(snbv::sim::scenePath(kScenes, name));
    ASSERT_TRUE(scene) << scene.error();
    SimCameraConfig analytic = cleanConfig(), bvh = cleanConfig();
    bvh.analytic_room = false;
    auto a = SimCamera::create(scene.value(), analytic);
    auto b = SimCamera::create(scene.value(), bvh);
    ASSERT_TRUE(a && b);
    SimFrame fa = a.value()->makeFrame(), fb = b.value()->makeFrame();
    const Eigen::AlignedBox3d& room = scene->room_W;
    std::size_t shell = 0;
    for (int k = 0; k < 8; ++k) {
      // Poses on a diagonal of the room (0.3 m from the walls), turning 100° per frame,
      // pitched between 40° down and 30° up.
      const double s = (k + 0.5) / 8.0;
      Eigen::Isometry3d T_W_B = Eigen::Isometry3d::Identity();
      T_W_B.translation() =
          room.min() + Eigen::Vector3d(0.3, 0.3, 0.3) + s * (room.sizes() - Eigen::Vector3d(0.6, 0.6, 0.6));
      T_W_B.linear() = Eigen::AngleAxisd(1.745 * k, Eigen::Vector3d::UnitZ()).toRotationMatrix();
      const Eigen::Isometry3d T_W_C = T_W_B * snbv::sim::cameraMount({0.1, 0, 0}, 40.0 - 10.0 * k);
      ASSERT_TRUE(a.value()->render(T_W_C, snbv::TimePoint{}, fa).isOk());
      ASSERT_TRUE(b.value()->render(T_W_C, snbv::TimePoint{}, fb).isOk());
      std::size_t other_object = 0;
      double max_err = 0.0;
      for (std::size_t i = 0; i < fa.depth_object.size(); ++i) {
        if (fa.depth_object[i] != fb.depth_object[i]) {
          ++other_object;  // only where a ray grazes an edge, within float rounding
          continue;
        }
        shell += fa.depth_object[i] != 0 && fa.depth_object[i] <= scene->room_shell_objects;
        max_err = std::max(max_err, static_cast<double>(std::abs(fa.depth_true_m[i] - fb.depth_true_m[i])));
        EXPECT_EQ(fa.depth_m[i] == 0.0f, fb.depth_m[i] == 0.0f) << name << " frame " << k << " pixel " << i;
      }
      EXPECT_LE(other_object, 20u) << name << " frame " << k;
      EXPECT_LT(max_err, 2e-6) << name << " frame " << k;
      EXPECT_EQ(fa.masks.mask_count, fb.masks.mask_count) << name << " frame " << k;
    }
    EXPECT_GT(shell, 8u * 20000u) << name;  // the shell was in view
  }
}

TEST(SimCamera, FromOutsideTheRoomTheOuterFaceOfTheWallIsSeen) {
  const Scene scene = sceneFrom(kEmptyRoom);  // walls 0.1 m thick outside the 10 × 10 m room
  auto cam = SimCamera::create(scene, cleanConfig());
  ASSERT_TRUE(cam);
  SimFrame f = cam.value()->makeFrame();
  ASSERT_TRUE(cam.value()->render(lookingEast({-2.0, 5.0, 1.5}), snbv::TimePoint{}, f).isOk());
  const std::size_t centre = f.depth_object.size() / 2;
  ASSERT_NE(f.depth_object[centre], 0);
  EXPECT_EQ(scene.objects[f.depth_object[centre] - 1u].name, "wall_west");
  EXPECT_NEAR(f.depth_m[centre], 1.9, 1e-6);
}

TEST(SimCamera, AnOpenRoomShowsNothingAboveItsWalls) {
  const Scene scene = sceneFrom(
      "name: open\nroom: {size_m: [10, 10, 3], ceiling: false}\nstart: {position_m: [5, 5, 1.5]}\n");
  SimCameraConfig bvh = cleanConfig();
  bvh.analytic_room = false;
  auto a = SimCamera::create(scene, cleanConfig());
  auto b = SimCamera::create(scene, bvh);
  ASSERT_TRUE(a && b);
  SimFrame fa = a.value()->makeFrame(), fb = b.value()->makeFrame();
  Eigen::Isometry3d T_W_B = Eigen::Isometry3d::Identity();
  T_W_B.translation() = Eigen::Vector3d(8.0, 5.0, 2.0);
  const Eigen::Isometry3d T_W_C = T_W_B * snbv::sim::cameraMount({0, 0, 0}, -30.0);  // 30° up, facing east
  ASSERT_TRUE(a.value()->render(T_W_C, snbv::TimePoint{}, fa).isOk());
  ASSERT_TRUE(b.value()->render(T_W_C, snbv::TimePoint{}, fb).isOk());
  EXPECT_EQ(fa.depth_object[0], 0);  // the top-left ray leaves over the east wall
  std::size_t sky = 0, other_object = 0;
  for (std::size_t i = 0; i < fa.depth_object.size(); ++i) {
    sky += fa.depth_object[i] == 0;
    other_object += fa.depth_object[i] != fb.depth_object[i];
  }
  EXPECT_GT(sky, fa.depth_object.size() / 10);
  EXPECT_LE(other_object, 5u);
}

TEST(ShippedScenes, VoxeliseAndRenderWithTheTargetOutOfViewAtTheStart) {
  for (const char* name :
       {"collapsed_room", "kitchen_dining", "kitchen_dining_multi", "warehouse_aisles", "apartment_rooms"}) {
    auto scene = snbv::sim::loadScene(snbv::sim::scenePath(kScenes, name));
    ASSERT_TRUE(scene) << scene.error();
    auto voxels = snbv::sim::voxelise(scene.value(), 0.1);
    ASSERT_TRUE(voxels) << voxels.error();
    EXPECT_GT(voxels->surface_count, 1000u) << name;
    EXPECT_GT(voxels->free_count, voxels->surface_count) << name;
    for (const auto& roi : voxels->roi) {
      EXPECT_GT(roi.target_surface, 50u) << name;
      EXPECT_GT(roi.surface, roi.target_surface) << name;  // the surroundings are in the ROI
    }
    auto cam = SimCamera::create(scene.value(), SimCameraConfig{});
    ASSERT_TRUE(cam) << cam.error();
    SimFrame f = cam.value()->makeFrame();
    Eigen::Isometry3d T_W_B = Eigen::Isometry3d::Identity();
    T_W_B.translation() = scene->start_p_W;
    T_W_B.linear() = Eigen::AngleAxisd(scene->start_yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    ASSERT_TRUE(
        cam.value()->render(T_W_B * snbv::sim::cameraMount({0.1, 0, 0}, 10.0), snbv::TimePoint{}, f).isOk());
    std::size_t readings = 0;
    for (const float d : f.depth_m) readings += d > 0.0f;
    EXPECT_GT(readings, f.depth_m.size() / 3) << name;
    for (const auto& t : scene->truth) {
      std::size_t seen = 0;
      for (const auto o : f.rgb_object) seen += o != 0 && scene->objects[o - 1u].instance_id == t.instance_id;
      EXPECT_EQ(seen, 0u) << name << ": target instance " << t.instance_id << " in view from the start";
    }
  }
}

TEST(GroundTruth, AlignedBoxVoxelisesToItsShellAndInterior) {
  const Scene scene =
      sceneFrom(std::string(kEmptyRoom) +
                "objects:\n  - {name: cube, class: suitcase, instance_id: 1, position_m: [2.55, 2.55, 1.55],"
                " parts: [{shape: box, size_m: [1, 1, 1]}]}\n");
  auto g = snbv::sim::voxelise(scene, 0.1);
  ASSERT_TRUE(g) << g.error();
  // Faces at 2.05 and 3.05 cut voxels 20 and 30: an 11³ shell around a 9³ interior.
  std::size_t shell = 0, inside = 0;
  for (int z = 10; z <= 20; ++z) {
    for (int y = 20; y <= 30; ++y) {
      for (int x = 20; x <= 30; ++x) {
        const std::size_t i = g->index(x, y, z);
        shell += g->state[i] == snbv::sim::VoxelTruth::kSurface && g->instance[i] == 1;
        inside += g->state[i] == snbv::sim::VoxelTruth::kInterior;
      }
    }
  }
  EXPECT_EQ(shell, 11u * 11u * 11u - 9u * 9u * 9u);
  EXPECT_EQ(inside, 9u * 9u * 9u);
  EXPECT_EQ(g->dims, Eigen::Vector3i(100, 100, 30));
  // Room boundary layers are the walls' surface; everything else is free.
  EXPECT_EQ(g->surface_count, shell + (100u * 100u * 30u - 98u * 98u * 28u));
}

TEST(GroundTruth, FastOverlapAgreesWithThePlainSeparatingAxisTest) {
  // The voxeliser's per-triangle tester against triangleBoxOverlap (the reference), on a
  // scene with every primitive kind, turned at odd angles.
  const Scene scene =
      sceneFrom(std::string(kEmptyRoom) +
                "objects:\n  - {name: mix, class: chair, instance_id: 1, position_m: [3, 3, 1],"
                " rpy_deg: [13, 27, 41], parts: [{shape: box, size_m: [0.7, 0.3, 0.5]},"
                " {shape: cylinder, position_m: [0.8, 0, 0], radius_m: 0.2, length_m: 0.6},"
                " {shape: sphere, position_m: [0, 0.9, 0], radius_m: 0.25},"
                " {shape: capsule, position_m: [0, -0.9, 0.2], rpy_deg: [40, 10, 0], radius_m: 0.1,"
                " length_m: 0.5}]}\n");
  const double vs = 0.07;
  auto g = snbv::sim::voxelise(scene, vs);
  ASSERT_TRUE(g);
  const Eigen::Vector3d half = Eigen::Vector3d::Constant(0.5 * vs * (1.0 + 1e-6));
  std::vector<std::size_t> mix;
  std::vector<Eigen::AlignedBox3d> bounds;
  for (std::size_t t = 0; t < scene.triangles.size(); ++t) {
    if (scene.objects[scene.triangle_object[t]].name != "mix") continue;
    mix.push_back(t);
    Eigen::AlignedBox3d b;
    for (const auto v : scene.triangles[t]) b.extend(scene.vertices_W[v].cast<double>());
    bounds.push_back(b);
  }
  std::size_t surface = 0;
  for (int z = 5; z < 25; ++z) {
    for (int y = 35; y < 55; ++y) {
      for (int x = 35; x < 55; ++x) {
        bool ref = false;
        const Eigen::AlignedBox3d voxel(g->centre(x, y, z) - half, g->centre(x, y, z) + half);
        for (std::size_t m = 0; m < mix.size() && !ref; ++m) {
          if (!voxel.intersects(bounds[m])) continue;
          const auto& tri = scene.triangles[mix[m]];
          ref = snbv::sim::triangleBoxOverlap(
              g->centre(x, y, z), half, scene.vertices_W[tri[0]].cast<double>(),
              scene.vertices_W[tri[1]].cast<double>(), scene.vertices_W[tri[2]].cast<double>());
        }
        const std::size_t i = g->index(x, y, z);
        const bool fast = g->state[i] == snbv::sim::VoxelTruth::kSurface && g->instance[i] == 1;
        EXPECT_EQ(fast, ref) << x << " " << y << " " << z;
        surface += fast;
      }
    }
  }
  EXPECT_GT(surface, 200u);
}
