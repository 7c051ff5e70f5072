// Integration: the fast projective integrator against the plain reference, free-space
// carving, label fusion, bad input, and the fixed-memory guarantees.
#include "snbv/mapping/integrator.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <ostream>
#include <string>

#include "map_compare.hpp"
#include "snbv/testing/allocation_counter.hpp"
#include "synthetic_scene.hpp"
#include "test_map.hpp"

namespace snbv::mapping {
namespace {

using snbv::testing::AllocationCounter;
using namespace snbv::mapping::testing;
using namespace snbv::testing;

MappingConfig testConfig(double voxel_m, int block_voxels = 8, std::int64_t pool = 20000) {
  return mapConfig(voxel_m, pool, 848, 480, block_voxels);
}

std::unique_ptr<DepthIntegrator> makeFast(SemanticTsdfMap& map) {
  auto i = DepthIntegrator::create(map);
  EXPECT_TRUE(i.hasValue());
  return std::move(i).value();
}

struct AgreementCase {
  ReferenceIntegrator::Mode mode;
  double voxel_m;
  int block_voxels;
  int width, height;
  int frames;
};

void PrintTo(const AgreementCase& c, std::ostream* os) {
  *os << (c.mode == ReferenceIntegrator::Mode::kOwnPixel ? "own-pixel" : "every-ray") << ", " << c.voxel_m
      << " m, n=" << c.block_voxels << ", " << c.width << "x" << c.height << ", " << c.frames << " frames";
}

class FastVsReference : public ::testing::TestWithParam<AgreementCase> {};

TEST_P(FastVsReference, AgreeOnStateDistanceAndLabels) {
  const AgreementCase p = GetParam();
  const Scene scene = furnishedRoom();
  const PinholeIntrinsics k = d435Intrinsics(p.width, p.height);
  auto ref_map = makeMap(testConfig(p.voxel_m, p.block_voxels));
  auto fast_map = makeMap(testConfig(p.voxel_m, p.block_voxels));
  ReferenceIntegrator ref(*ref_map, p.mode);
  auto fast = makeFast(*fast_map);
  const auto poses = roomPath(p.frames);
  for (const auto& T : poses) {
    const RenderedFrame f = render(scene, k, T);
    const DepthImage d = f.depth();
    const LabelImage l = f.labels();
    ASSERT_TRUE(ref.integrate(d, &l).isOk());
    ASSERT_TRUE(fast->integrate(d, &l).isOk());
    // Both count the same pixels.
    EXPECT_EQ(ref.lastFrame().pixels_used, fast->lastFrame().pixels_used);
    EXPECT_EQ(ref.lastFrame().pixels_over_range, fast->lastFrame().pixels_over_range);
  }
  const MapComparison c = compareMaps(*ref_map, *fast_map);
  std::printf(
      "%s: voxel %.2f m, n=%d, %dx%d, %d frames: observed in both %llu, state agreement %.4f, "
      "distance within a voxel %.4f (max err %.3f m), only ref %llu, only fast %llu, "
      "agreement over the union %.4f, in front of the surface %.4f, labels agree %.4f of %llu\n",
      p.mode == ReferenceIntegrator::Mode::kOwnPixel ? "own-pixel reference" : "every-ray reference",
      p.voxel_m, p.block_voxels, p.width, p.height, p.frames, static_cast<unsigned long long>(c.known_both),
      c.stateAgreement(), c.distanceAgreement(), static_cast<double>(c.max_distance_error_m),
      static_cast<unsigned long long>(c.only_a), static_cast<unsigned long long>(c.only_b),
      c.unionAgreement(), c.frontAgreement(), c.labelAgreement(),
      static_cast<unsigned long long>(c.labelled_both));
  for (int i = 0; i < 3; ++i) {
    std::printf("  ref %-8s -> fast unknown %9llu free %9llu occupied %9llu\n", toString(VoxelState(i)),
                static_cast<unsigned long long>(c.confusion[i][0]),
                static_cast<unsigned long long>(c.confusion[i][1]),
                static_cast<unsigned long long>(c.confusion[i][2]));
  }
  EXPECT_GT(c.known_both, 10000u);
  if (p.mode == ReferenceIntegrator::Mode::kOwnPixel) {
    // Same estimator: the fast one must reproduce it.
    EXPECT_GE(c.stateAgreement(), 0.99);
    EXPECT_GE(c.distanceAgreement(), 0.99);
    EXPECT_GE(c.labelAgreement(), 0.99);
    // The observed sets differ only at the frustum's edge (rays vs voxel centres).
    EXPECT_LE(static_cast<double>(c.only_a + c.only_b), 0.15 * static_cast<double>(c.known_both));
  } else {
    // voxblox's every-ray estimator mixes the rays crossing a voxel; behind slanted
    // surfaces the drop-off weights and the cut at −τ bias that mixture towards 0, so
    // states there differ (see README). In front of the surface both agree.
    EXPECT_GE(c.frontAgreement(), 0.98);
    EXPECT_GE(c.stateAgreement(), 0.94);
    EXPECT_GE(c.distanceAgreement(), 0.97);
    EXPECT_GE(c.labelAgreement(), 0.99);
  }
}

std::string caseName(const ::testing::TestParamInfo<AgreementCase>& info) {
  const AgreementCase& c = info.param;
  return std::string(c.mode == ReferenceIntegrator::Mode::kOwnPixel ? "OwnPixel" : "EveryRay") + "_" +
         std::to_string(static_cast<int>(c.voxel_m * 100.0 + 0.5)) + "cm_n" + std::to_string(c.block_voxels) +
         "_" + std::to_string(c.width) + "x" + std::to_string(c.height);
}

INSTANTIATE_TEST_SUITE_P(
    Scenes, FastVsReference,
    ::testing::Values(AgreementCase{ReferenceIntegrator::Mode::kOwnPixel, 0.10, 8, 212, 120, 12},
                      AgreementCase{ReferenceIntegrator::Mode::kOwnPixel, 0.10, 16, 320, 180, 4},
                      AgreementCase{ReferenceIntegrator::Mode::kOwnPixel, 0.05, 8, 212, 120, 8},
                      AgreementCase{ReferenceIntegrator::Mode::kEveryRay, 0.10, 8, 212, 120, 12},
                      AgreementCase{ReferenceIntegrator::Mode::kEveryRay, 0.05, 8, 212, 120, 8}),
    caseName);

// One wall 3 m ahead of a camera at the origin looking along +x.
struct WallRig {
  Scene scene;
  PinholeIntrinsics k = d435Intrinsics(64, 48);
  Eigen::Isometry3d T_W_C = cameraPose({0.0, 0.0, 1.0}, 0.0);
  WallRig() {
    scene.has_room = false;
    scene.boxes.push_back({{3.0, -10.0, -10.0}, {3.5, 10.0, 10.0}, 9, 61});
  }
};

TEST(Integrate, CarvesFreeSpaceUpToTheSurfaceAndMarksTheSurface) {
  WallRig rig;
  const RenderedFrame f = render(rig.scene, rig.k, rig.T_W_C);
  auto map = makeMap(testConfig(0.1));
  auto fast = makeFast(*map);
  const DepthImage d = f.depth();
  ASSERT_TRUE(fast->integrate(d, nullptr).isOk());
  for (float x = 0.35f; x < 2.8f; x += 0.1f)
    EXPECT_EQ(map->stateAt({x, 0.05f, 1.05f}), VoxelState::kFree) << x;
  EXPECT_EQ(map->stateAt({2.95f, 0.05f, 1.05f}), VoxelState::kOccupied);
  EXPECT_EQ(map->stateAt({3.05f, 0.05f, 1.05f}), VoxelState::kOccupied);
  EXPECT_NEAR(map->distanceAt({2.95f, 0.05f, 1.05f}), 0.05f, 0.01f);
  EXPECT_EQ(map->stateAt({3.45f, 0.05f, 1.05f}), VoxelState::kUnknown);  // beyond τ behind the wall
  EXPECT_EQ(map->stateAt({-0.5f, 0.05f, 1.05f}), VoxelState::kUnknown);  // behind the camera
  // The visibility ray from the camera stops at the wall.
  const RayResult r = map->castRay({0.0f, 0.05f, 1.05f}, {1.0f, 0.0f, 0.0f}, 5.0f);
  EXPECT_TRUE(r.hit_occupied);
  EXPECT_EQ(r.last_voxel.x, 29);
}

TEST(Integrate, BadPixelsAreSkippedAndCounted) {
  WallRig rig;
  RenderedFrame f = render(rig.scene, rig.k, rig.T_W_C);
  const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
  const float bad[] = {nan, inf, -inf, 0.0f, -1.0f, 0.05f, 5.5f, 1e30f};
  for (std::size_t i = 0; i < std::size(bad); ++i) f.depth_m[i * 97] = bad[i];
  auto map = makeMap(testConfig(0.1));
  auto fast = makeFast(*map);
  auto ref_map = makeMap(testConfig(0.1));
  ReferenceIntegrator ref(*ref_map);
  const DepthImage d = f.depth();
  ASSERT_TRUE(fast->integrate(d, nullptr).isOk());
  ASSERT_TRUE(ref.integrate(d, nullptr).isOk());
  for (const FrameReport& r : {fast->lastFrame(), ref.lastFrame()}) {
    EXPECT_EQ(r.pixels_nan_inf, 3u);
    EXPECT_EQ(r.pixels_nonpositive, 2u);
    EXPECT_EQ(r.pixels_too_close, 1u);
    EXPECT_EQ(r.pixels_over_range, 2u);
    EXPECT_EQ(r.pixels_used, 64u * 48u - 8u);
  }
  EXPECT_EQ(fast->counters().pixels.pixelsSkipped(), 8u);
  // A frame of nothing but bad pixels changes nothing.
  std::vector<float> junk(64 * 48, nan);
  for (std::size_t i = 0; i < junk.size(); i += 3) junk[i] = (i % 2) ? -2.0f : 99.0f;
  DepthImage j = d;
  j.depth_m = junk.data();
  MappingConfig no_clear = testConfig(0.1);
  no_clear.clear_beyond_range = false;  // else the 99 m readings clear free space (next test)
  auto empty = makeMap(no_clear);
  auto fast2 = makeFast(*empty);
  ASSERT_TRUE(fast2->integrate(j, nullptr).isOk());
  EXPECT_EQ(empty->stats().blocks_in_use, 0u);
  EXPECT_EQ(fast2->lastFrame().pixels_used, 0u);
  EXPECT_EQ(fast2->lastFrame().pixelsSkipped(), 64u * 48u);
}

std::uint64_t mapChecksum(const SemanticTsdfMap& m) {
  std::uint64_t h = 1469598103934665603ull;
  m.forEachBlock([&](std::uint32_t s) {
    const auto* t = reinterpret_cast<const unsigned char*>(m.tsdfBlock(s));
    for (std::size_t i = 0; i < sizeof(TsdfVoxel) * static_cast<std::size_t>(m.voxelsPerBlock()); ++i) {
      h = (h ^ t[i]) * 1099511628211ull;
    }
  });
  return h;
}

TEST(Integrate, ReadingsBeyondRangeClearFreeSpaceOnly) {
  // Every pixel reads 8 m, beyond the 5 m range: the voxels in front of 5 m along the
  // pixels become FREE (voxblox allow_clear), nothing becomes OCCUPIED or labelled, and
  // nothing beyond 5 m changes; the reference integrator does the same. Off: nothing.
  WallRig rig;
  RenderedFrame f = render(rig.scene, rig.k, rig.T_W_C);
  std::fill(f.depth_m.begin(), f.depth_m.end(), 8.0f);
  const DepthImage d = f.depth();
  const LabelImage l = f.labels();
  auto map = makeMap(testConfig(0.1));
  auto fast = makeFast(*map);
  auto ref_map = makeMap(testConfig(0.1));
  ReferenceIntegrator ref(*ref_map, ReferenceIntegrator::Mode::kOwnPixel);
  ASSERT_TRUE(fast->integrate(d, &l).isOk());
  ASSERT_TRUE(ref.integrate(d, &l).isOk());
  for (const FrameReport& r : {fast->lastFrame(), ref.lastFrame()}) {
    EXPECT_EQ(r.pixels_over_range, 64u * 48u);
    EXPECT_EQ(r.pixels_used, 0u);
    EXPECT_EQ(r.label_updates, 0u);
  }
  for (const SemanticTsdfMap* m : {map.get(), ref_map.get()}) {
    for (float x = 0.35f; x < 4.9f; x += 0.1f)
      EXPECT_EQ(m->stateAt({x, 0.05f, 1.05f}), VoxelState::kFree) << x;
    EXPECT_EQ(m->stateAt({5.15f, 0.05f, 1.05f}), VoxelState::kUnknown);
    EXPECT_EQ(m->stateAt({7.95f, 0.05f, 1.05f}), VoxelState::kUnknown);  // no surface at the reading
    const auto counts = m->countStates();
    EXPECT_EQ(counts.occupied, 0u);
    EXPECT_GT(counts.free, 10000u);
  }
  const MapComparison c = compareMaps(*ref_map, *map);
  EXPECT_GE(c.stateAgreement(), 0.99);
  MappingConfig off = testConfig(0.1);
  off.clear_beyond_range = false;
  auto untouched = makeMap(off);
  auto fast_off = makeFast(*untouched);
  ASSERT_TRUE(fast_off->integrate(d, &l).isOk());
  EXPECT_EQ(untouched->stats().blocks_in_use, 0u);
}

TEST(Integrate, MalformedFramesAreRejectedBeforeTheMapIsTouched) {
  WallRig rig;
  const RenderedFrame f = render(rig.scene, rig.k, rig.T_W_C);
  auto map = makeMap(testConfig(0.1));
  auto fast = makeFast(*map);
  ReferenceIntegrator ref(*map);
  const DepthImage good = f.depth();
  const LabelImage labels = f.labels();
  ASSERT_TRUE(fast->integrate(good, &labels).isOk());
  const std::uint64_t before = mapChecksum(*map);
  const std::size_t blocks = map->stats().blocks_in_use;

  std::vector<DepthImage> bad(10, good);
  bad[9].intrinsics.fx_px = 1e-3;  // a 180° field of view
  bad[0].intrinsics.width_px = 0;
  bad[1].intrinsics.height_px = 100000;
  bad[2].intrinsics.fx_px = std::numeric_limits<double>::quiet_NaN();
  bad[3].intrinsics.fy_px = -10.0;
  bad[4].depth_m = nullptr;
  bad[5].T_W_C.translation().x() = std::numeric_limits<double>::quiet_NaN();
  bad[6].T_W_C.linear() *= 1.01;         // not a unit rotation
  bad[7].T_W_C.linear().col(0) *= -1.0;  // a reflection
  bad[8].T_W_C.linear()(0, 1) = std::numeric_limits<double>::infinity();
  for (const DepthImage& d : bad) {
    const Status s = fast->integrate(d, &labels);
    EXPECT_EQ(s.code(), StatusCode::kInvalidArgument) << s.message();
    EXPECT_EQ(ref.integrate(d, &labels).code(), StatusCode::kInvalidArgument);
  }
  LabelImage wrong = labels;
  wrong.width_px = 10;
  EXPECT_EQ(fast->integrate(good, &wrong).code(), StatusCode::kInvalidArgument);
  const IntegrationCounters& c = fast->counters();
  EXPECT_EQ(c.frames_rejected, 11u);
  EXPECT_EQ(c.rejected_size, 2u);
  EXPECT_EQ(c.rejected_intrinsics, 3u);
  EXPECT_EQ(c.rejected_buffer, 2u);
  EXPECT_EQ(c.rejected_pose, 4u);
  EXPECT_EQ(c.frames_integrated, 1u);
  EXPECT_EQ(mapChecksum(*map), before);
  EXPECT_EQ(map->stats().blocks_in_use, blocks);
}

TEST(Integrate, LabelsOnlyWhereTheRgbCameraSaw) {
  const Scene scene = furnishedRoom();
  const PinholeIntrinsics k = d435Intrinsics(212, 120);
  auto map = makeMap(testConfig(0.1));
  auto fast = makeFast(*map);
  // Look at the person (instance 7, class person = 1) from 2.5 m, so it sits in both frustums.
  const Eigen::Isometry3d T = cameraPose({4.5, 7.0, 1.2}, 0.0);
  const RenderedFrame f = render(scene, k, T);
  const DepthImage d = f.depth();
  const LabelImage l = f.labels();
  for (int i = 0; i < 3; ++i) ASSERT_TRUE(fast->integrate(d, &l).isOk());
  const LabelVoxel person = map->labelAt({6.75f, 7.0f, 1.0f});
  EXPECT_EQ(person.instance, 7);
  EXPECT_EQ(person.class_id, 1);
  EXPECT_GT(person.observations, 0);
  EXPECT_FLOAT_EQ(person.confidence(), 1.0f);
  int person_voxels = 0;
  map->forEachVoxelOfClass(1, 0.5f, [&](const GridIndex& v, const TsdfVoxel& t, const LabelVoxel& lv) {
    ++person_voxels;
    EXPECT_EQ(lv.instance, 7);
    EXPECT_LT(std::abs(t.distance_m), map->truncation());
    const Eigen::Vector3f c = map->voxelCenter(v);
    EXPECT_NEAR((c.head<2>() - Eigen::Vector2f(7.0f, 7.0f)).norm(), 0.22f, 0.35f);
  });
  EXPECT_GT(person_voxels, 20);
  // The floor right below the camera's depth-only band (outside the 42° RGB vertical FOV
  // but inside the 58° depth one) is mapped but carries no label evidence.
  int mapped_unlabelled = 0;
  map->forEachBlock([&](std::uint32_t s) {
    const TsdfVoxel* t = map->tsdfBlock(s);
    const LabelVoxel* lv = map->labelBlock(s);
    for (int i = 0; i < map->voxelsPerBlock(); ++i) {
      if (map->stateOf(t[i]) == VoxelState::kOccupied && lv[i].observations == 0) ++mapped_unlabelled;
    }
  });
  EXPECT_GT(mapped_unlabelled, 50);
}

TEST(Integrate, ConflictingLabelsVoteAsInVoxbloxPlusPlus) {
  WallRig rig;
  RenderedFrame f = render(rig.scene, rig.k, rig.T_W_C);
  auto map = makeMap(testConfig(0.1));
  auto fast = makeFast(*map);
  const DepthImage d = f.depth();
  const Eigen::Vector3f wall(2.95f, 0.05f, 1.05f);
  const auto label = [&](std::uint16_t inst, ClassId cls) {
    std::fill(f.instance.begin(), f.instance.end(), inst);
    std::fill(f.class_id.begin(), f.class_id.end(), cls);
    const LabelImage l = f.labels();
    ASSERT_TRUE(fast->integrate(d, &l).isOk());
  };
  label(3, 61);
  label(3, 61);
  label(3, 61);
  label(5, 57);  // one dissenting frame: the label stays, confidence drops
  LabelVoxel v = map->labelAt(wall);
  EXPECT_EQ(v.instance, 3);
  EXPECT_EQ(v.observations, 4);
  EXPECT_EQ(v.label_count, 2);
  EXPECT_FLOAT_EQ(v.confidence(), 0.5f);
  label(5, 57);
  label(5, 57);  // count is 0 now; the label is held with confidence 0
  EXPECT_EQ(map->labelAt(wall).label_count, 0);
  EXPECT_EQ(map->labelAt(wall).instance, 3);
  label(5, 57);  // the next vote takes over
  v = map->labelAt(wall);
  EXPECT_EQ(v.instance, 5);
  EXPECT_EQ(v.class_id, 57);
  EXPECT_EQ(v.label_count, 1);
  label(kNotSeenByRgb, 0);  // no evidence: nothing changes
  EXPECT_EQ(map->labelAt(wall).observations, 7);
  label(6, 200);  // class outside COCO → background, counted
  EXPECT_GT(fast->lastFrame().label_bad_class, 0u);
}

// Floor and walls of the room lie on voxel faces and are mostly seen at grazing angles,
// where the along-ray distance of the voxel centres on either side exceeds the band. With
// occupied_behind_surface the observed layer behind every surface is OCCUPIED: no floor
// column without an OCCUPIED voxel and no FREE voxel inside a solid.
TEST(Integrate, OccupiedBehindSurfaceClosesGrazingHoles) {
  const Scene scene = furnishedRoom();
  for (bool behind : {false, true}) {
    MappingConfig c = testConfig(0.1);
    c.occupied_behind_surface = behind;
    auto map = makeMap(c);
    auto fast = makeFast(*map);
    for (const auto& T : roomPath(16)) {
      const RenderedFrame f = render(scene, d435Intrinsics(212, 120), T);
      const DepthImage d = f.depth();
      ASSERT_TRUE(fast->integrate(d, nullptr).isOk());
    }
    int columns = 0, holes = 0;
    for (int x = 0; x < 100; ++x) {
      for (int y = 0; y < 100; ++y) {
        const VoxelView below = map->voxel({x, y, -1}), above = map->voxel({x, y, 0});
        if (below.state == VoxelState::kUnknown && above.state == VoxelState::kUnknown) continue;
        if (scene.insideSolid({(x + 0.5) * 0.1, (y + 0.5) * 0.1, 0.05})) continue;
        ++columns;
        holes += below.state != VoxelState::kOccupied && above.state != VoxelState::kOccupied;
      }
    }
    std::uint64_t free_total = 0, free_inside = 0;
    map->forEachBlock([&](std::uint32_t s) {
      const GridIndex b = map->header(s).index;
      for (int i = 0; i < map->voxelsPerBlock(); ++i) {
        if (map->stateOf(map->tsdfBlock(s)[i]) != VoxelState::kFree) continue;
        ++free_total;
        const GridIndex v{b.x * 8 + i % 8, b.y * 8 + (i / 8) % 8, b.z * 8 + i / 64};
        free_inside += scene.insideSolid(map->voxelCenter(v).cast<double>());
      }
    });
    std::printf(
        "occupied_behind_surface=%d: floor columns %d, without OCCUPIED %d; FREE voxels %llu, inside solids "
        "%llu\n",
        behind, columns, holes, static_cast<unsigned long long>(free_total),
        static_cast<unsigned long long>(free_inside));
    ASSERT_GT(columns, 1000);
    if (behind) {
      EXPECT_LE(holes, columns / 50);
      EXPECT_LE(free_inside, free_total / 1000);
    }
  }
}

TEST(Integrate, NoHeapAllocationPerFrameAfterWarmUp) {
  const Scene scene = furnishedRoom();
  const PinholeIntrinsics k = d435Intrinsics(212, 120);
  std::vector<RenderedFrame> frames;
  for (const auto& T : roomPath(8)) frames.push_back(render(scene, k, T));
  auto map = makeMap(testConfig(0.1));
  auto fast = makeFast(*map);
  ReferenceIntegrator ref(*map, ReferenceIntegrator::Mode::kEveryRay);
  std::vector<DepthImage> depth;
  std::vector<LabelImage> labels;
  for (const auto& f : frames) {
    depth.push_back(f.depth());
    labels.push_back(f.labels());
  }
  for (std::size_t i = 0; i < frames.size(); ++i) ASSERT_TRUE(fast->integrate(depth[i], &labels[i]).isOk());
  std::uint64_t allocations = 0;
  bool all_ok = true;
  {
    AllocationCounter heap;
    for (int pass = 0; pass < 3; ++pass) {
      for (std::size_t i = 0; i < frames.size(); ++i) {
        all_ok &= fast->integrate(depth[i], &labels[i]).isOk();
        if (pass == 0) all_ok &= ref.integrate(depth[i], &labels[i]).isOk();
      }
    }
    DepthImage broken = depth[0];
    broken.T_W_C.linear() *= 2.0;
    all_ok &= !fast->integrate(broken, nullptr).isOk();
    allocations = heap.count();
  }
  EXPECT_TRUE(all_ok);
  EXPECT_EQ(allocations, 0u);
  EXPECT_GT(fast->lastFrame().voxel_updates, 1000u);
}

long residentPages() {
  std::ifstream statm("/proc/self/statm");
  long size = 0, resident = 0;
  statm >> size >> resident;
  return resident;
}

TEST(Integrate, ResidentMemoryStaysFlatOverAThousandFramesWithAFullPool) {
  const Scene scene = furnishedRoom();
  const PinholeIntrinsics k = d435Intrinsics(106, 60);
  std::vector<RenderedFrame> frames;
  for (const auto& T : roomPath(40)) frames.push_back(render(scene, k, T));
  // A pool too small for the room: eviction runs all the time.
  MappingConfig c = testConfig(0.1);
  c.pool_blocks = 300;
  c.evict_distance_m = 5.0;
  auto map = makeMap(c);
  auto fast = makeFast(*map);
  for (const auto& f : frames) {
    const DepthImage d = f.depth();
    const LabelImage l = f.labels();
    (void)fast->integrate(d, &l);
  }
  const long before = residentPages();
  std::uint64_t refused_frames = 0;
  for (int i = 0; i < 1000; ++i) {
    const RenderedFrame& f = frames[static_cast<std::size_t>(i) % frames.size()];
    const DepthImage d = f.depth();
    const LabelImage l = f.labels();
    const Status s = fast->integrate(d, &l);
    refused_frames += s.code() == StatusCode::kResourceExhausted;
  }
  const long after = residentPages();
  std::printf(
      "RSS %ld -> %ld pages over 1000 frames; pool %zu/%zu blocks, %llu evicted, %llu refused, "
      "%llu partial frames\n",
      before, after, map->stats().blocks_in_use, map->stats().blocks_capacity,
      static_cast<unsigned long long>(map->stats().blocks_evicted),
      static_cast<unsigned long long>(map->stats().blocks_refused),
      static_cast<unsigned long long>(refused_frames));
  EXPECT_LE(after - before, 8);  // ≤ 32 KiB of noise (the test harness), not the map
  EXPECT_EQ(map->stats().blocks_in_use, map->stats().blocks_capacity);
  EXPECT_GT(map->stats().blocks_evicted + map->stats().blocks_refused, 0u);
  EXPECT_EQ(fast->counters().frames_integrated, 1040u);
}

}  // namespace
}  // namespace snbv::mapping
