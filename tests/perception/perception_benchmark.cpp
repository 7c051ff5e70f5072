// Per-frame cost of the image-side semantics on a RealSense-D435-like depth camera
// (87°×58°, 848×480 and 424×240) in a furnished 10×10×2.5 m room: depth segmentation
// alone, and the whole labeller (segmentation + registration + association + instance
// matching with a map prediction). Prints ms per frame (Google Benchmark).
//
//   build/ci/tests/perception/perception_benchmark --benchmark_counters_tabular=true

#include <benchmark/benchmark.h>

#include "frame_fixture.hpp"
#include "snbv/perception/semantic_labeler.hpp"

namespace snbv {
namespace {

using testing::Detection;

testing::Scene furnishedRoom() {
  testing::Scene s;
  s.has_room = false;
  s.planes.push_back({Eigen::Vector3d::UnitZ(), 0.0, 2});    // floor
  s.planes.push_back({-Eigen::Vector3d::UnitZ(), -2.5, 3});  // ceiling
  s.planes.push_back({Eigen::Vector3d::UnitX(), 5.0, 4});    // walls at ±5 m
  s.planes.push_back({-Eigen::Vector3d::UnitX(), 5.0, 5});
  s.planes.push_back({Eigen::Vector3d::UnitY(), 5.0, 6});
  s.planes.push_back({-Eigen::Vector3d::UnitY(), 5.0, 7});
  int id = 10;
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j) {
      const double x = -3.5 + 2.3 * i;
      const double y = -3.5 + 2.3 * j;
      const double hgt = 0.4 + 0.25 * ((i + 2 * j) % 4);
      s.boxes.push_back(
          {{x, y, 0.0}, {x + 0.6 + 0.1 * j, y + 0.5 + 0.1 * i, hgt}, static_cast<std::uint16_t>(id++)});
    }
  }
  return s;
}

struct Bench {
  explicit Bench(int w, int h) : rig(w, h, w * 3 / 4, h * 4 / 5) {
    const testing::Scene scene = furnishedRoom();
    std::vector<Detection> detections;
    const ClassId classes[] = {*classId("chair"), *classId("couch"), *classId("dining table"),
                               *classId("refrigerator")};
    for (int k = 0; k < 16; ++k) detections.push_back({10 + k, classes[k % 4], 0.9f});
    for (int k = 0; k < 8; ++k) {
      const double a = 0.7 * k;
      const Eigen::Vector3d eye(1.5 * std::cos(a), 1.5 * std::sin(a), 1.4);
      frames.push_back(
          testing::renderFrame(scene, rig, testing::lookAt(eye, {-eye.x(), -eye.y(), 0.6}), detections));
    }
    for (auto& f : frames) f.bind();
  }
  testing::Rig rig;
  std::vector<testing::Frame> frames;
};

void segment(benchmark::State& state) {
  const int threads = static_cast<int>(state.range(2));
  const int previous = setOpenCvThreads(threads);
  Bench b(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
  DepthSegmenter seg(b.rig.config.camera, b.rig.config.segmentation);
  std::size_t k = 0;
  std::uint64_t segments = 0;
  for (auto _ : state) {
    const Status s = seg.segment(b.frames[k++ % b.frames.size()].image);
    benchmark::DoNotOptimize(s);
    segments += seg.lastFrame().segments;
  }
  state.counters["segments_per_frame"] =
      static_cast<double>(segments) / static_cast<double>(state.iterations());
  setOpenCvThreads(previous);
}

void label(benchmark::State& state) {
  const int threads = static_cast<int>(state.range(2));
  const int previous = setOpenCvThreads(threads);
  Bench b(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
  SemanticLabeler labeler(b.rig.config);
  LabelFrame out(b.rig.config.camera.depth_width_px, b.rig.config.camera.depth_height_px);
  // Warm the instance table, then predict each object's first id everywhere it shows.
  std::vector<std::vector<std::uint16_t>> predicted;
  for (auto& f : b.frames) {
    (void)labeler.label(f.image, f.masks, nullptr, out);
    std::vector<std::uint16_t> p(f.depth.size(), kNoInstance);
    for (std::size_t i = 0; i < p.size(); ++i) {
      const int o = f.depth_object[i];
      if (o >= 10) p[i] = static_cast<std::uint16_t>(o - 9);
    }
    predicted.push_back(std::move(p));
  }
  std::size_t k = 0;
  std::uint64_t labelled = 0;
  for (auto _ : state) {
    const std::size_t i = k++ % b.frames.size();
    const Status s = labeler.label(b.frames[i].image, b.frames[i].masks, predicted[i].data(), out);
    benchmark::DoNotOptimize(s);
    labelled += labeler.lastFrame().labelled_px;
  }
  state.counters["labelled_px_per_frame"] =
      static_cast<double>(labelled) / static_cast<double>(state.iterations());
  state.counters["instances"] = labeler.instances().size();
  state.counters["buffer_MB"] = static_cast<double>(labeler.bufferBytes()) / 1e6;
  setOpenCvThreads(previous);
}

// Args: depth width, height, OpenCV threads (1 = calling thread only, 0 = OpenCV default).
BENCHMARK(segment)
    ->Args({848, 480, 1})
    ->Args({848, 480, 0})
    ->Args({424, 240, 1})
    ->Unit(benchmark::kMillisecond);
BENCHMARK(label)
    ->Args({848, 480, 1})
    ->Args({848, 480, 0})
    ->Args({424, 240, 1})
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace snbv

BENCHMARK_MAIN();
