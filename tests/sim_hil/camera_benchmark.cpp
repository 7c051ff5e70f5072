// snbv_sim_benchmark: one 848×480 depth + 640×360 label frame (ray casting, noise, masks)
// on one core, for each shipped scene, from a pose inside the room looking at the target.
#include <benchmark/benchmark.h>

#include <cmath>
#include <string>

#include "snbv/sim_hil/camera.hpp"
#include "snbv/sim_hil/scene.hpp"

namespace {

void cameraFrame(benchmark::State& state, const char* scene_name, bool noisy, int segments = 24) {
  snbv::sim::TessellationConfig tess;
  tess.segments = segments;
  tess.rings = segments / 2;
  auto scene = snbv::sim::loadScene(
      snbv::sim::scenePath(std::string(SNBV_SOURCE_DIR) + "/config/scenes", scene_name), tess);
  if (!scene) {
    state.SkipWithError(scene.error().c_str());
    return;
  }
  snbv::sim::SimCameraConfig cc;
  cc.noise.depth = noisy ? snbv::sim::DepthNoise::kRealSense : snbv::sim::DepthNoise::kNone;
  cc.noise.segmentation =
      noisy ? snbv::sim::SegmentationNoise::kRealistic : snbv::sim::SegmentationNoise::kClean;
  auto camera = snbv::sim::SimCamera::create(scene.value(), cc);
  if (!camera) {
    state.SkipWithError(camera.error().c_str());
    return;
  }
  snbv::sim::SimFrame frame = camera.value()->makeFrame();
  // From the start pose, turning 15° per frame: views into every part of the room.
  const auto& s = scene.value();
  const Eigen::Isometry3d T_B_C = snbv::sim::cameraMount(Eigen::Vector3d(0.1, 0, 0), 10.0);
  int k = 0;
  for (auto _ : state) {
    Eigen::Isometry3d T_W_B = Eigen::Isometry3d::Identity();
    T_W_B.translation() = s.start_p_W;
    T_W_B.linear() =
        Eigen::AngleAxisd(s.start_yaw_rad + 0.2618 * k++, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    frame.frame_index = static_cast<std::uint64_t>(k);
    const snbv::Status st = camera.value()->render(T_W_B * T_B_C, snbv::TimePoint{}, frame);
    benchmark::DoNotOptimize(st);
    benchmark::DoNotOptimize(frame.depth_m.data());
  }
  const auto& stats = camera.value()->stats();
  state.counters["Mrays/s"] = benchmark::Counter(static_cast<double>(stats.depth_rays + stats.rgb_rays) / 1e6,
                                                 benchmark::Counter::kIsRate);
  state.counters["triangles"] = static_cast<double>(s.triangles.size());
}

}  // namespace

#define SCENE_BENCH(NAME)                                                                    \
  BENCHMARK_CAPTURE(cameraFrame, NAME##_clean, #NAME, false)->Unit(benchmark::kMillisecond); \
  BENCHMARK_CAPTURE(cameraFrame, NAME##_noisy, #NAME, true)->Unit(benchmark::kMillisecond);

SCENE_BENCH(collapsed_room)
SCENE_BENCH(kitchen_dining)
SCENE_BENCH(kitchen_dining_multi)
SCENE_BENCH(warehouse_aisles)
SCENE_BENCH(apartment_rooms)
// Coarser tessellation of curved primitives (16 segments instead of 24): what it buys.
BENCHMARK_CAPTURE(cameraFrame, collapsed_room_clean_16seg, "collapsed_room", false, 16)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(cameraFrame, apartment_rooms_clean_16seg, "apartment_rooms", false, 16)
    ->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
