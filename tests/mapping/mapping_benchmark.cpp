// Mapping benchmark (a harness, not a timed test): integrates the same synthetic frames of
// a RealSense-D435-like camera (87° × 58°, 5 m) in the furnished 10 × 10 × 2.5 m room,
// 100 poses along a path, into our map (TSDF + labels, one call per frame, one thread)
// and into OctoMap (insertPointCloud, same resolution, with and without discretize), and
// prints per-frame median and p95 in ms and the ratio ours / OctoMap.
//
//   mapping_benchmark [--frames N] [--octomap-raw-frames M] [--sizes 848x480,424x240]
//                     [--voxels 0.10,0.05] [--block 8]
// Run on an idle core for stable figures, e.g. `taskset -c 1 mapping_benchmark`.
#include <octomap/OcTree.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <string>
#include <vector>

#include "snbv/mapping/integrator.hpp"
#include "snbv/version/cli.hpp"
#include "synthetic_scene.hpp"

namespace {

using namespace snbv;
using namespace snbv::mapping;
using namespace snbv::testing;
using WallClock = std::chrono::steady_clock;

struct Figures {
  double median_ms = 0.0;
  double p95_ms = 0.0;
  std::size_t frames = 0;
};

Figures summarize(std::vector<double> ms) {
  Figures f;
  f.frames = ms.size();
  if (ms.empty()) return f;
  std::sort(ms.begin(), ms.end());
  const auto at = [&](double q) {
    const std::size_t i =
        std::min(ms.size() - 1, static_cast<std::size_t>(q * static_cast<double>(ms.size() - 1) + 0.5));
    return ms[i];
  };
  f.median_ms = at(0.5);
  f.p95_ms = at(0.95);
  return f;
}

double msSince(WallClock::time_point t0) {
  return std::chrono::duration<double, std::milli>(WallClock::now() - t0).count();
}

// CPU time of this thread: unaffected by time spent descheduled (the machine is shared).
double threadCpuMs() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) * 1e3 + static_cast<double>(ts.tv_nsec) * 1e-6;
}

octomap::Pointcloud toCloud(const RenderedFrame& f, float max_range_m) {
  octomap::Pointcloud cloud;
  const PinholeIntrinsics& k = f.intrinsics;
  cloud.reserve(f.depth_m.size());
  for (int v = 0; v < k.height_px; ++v) {
    for (int u = 0; u < k.width_px; ++u) {
      const float z = f.depth_m[static_cast<std::size_t>(v * k.width_px + u)];
      if (!(z >= 0.1f && z <= max_range_m)) continue;  // the same pixels our integrator uses
      const Eigen::Vector3d p_C((u - k.cx_px) / k.fx_px * z, (v - k.cy_px) / k.fy_px * z, z);
      const Eigen::Vector3d p_W = f.T_W_C * p_C;
      cloud.push_back(static_cast<float>(p_W.x()), static_cast<float>(p_W.y()), static_cast<float>(p_W.z()));
    }
  }
  return cloud;
}

/// "WxH" with 16 <= W, H <= 4096: a depth image size.
bool parseSize(const std::string& text, int* w, int* h) {
  char tail = 0;
  return std::sscanf(text.c_str(), "%dx%d%c", w, h, &tail) == 2 && *w >= 16 && *w <= 4096 && *h >= 16 &&
         *h <= 4096;
}

}  // namespace

int main(int argc, char** argv) {
  int frames_n = 100;
  int raw_frames = 10;
  int block = 8;
  bool octomap_on = true;
  int repeat = 3;
  std::vector<std::string> sizes{"848x480", "424x240"};
  std::vector<double> voxels{0.10, 0.05};
  CLI::App app{"mapping benchmark against OctoMap", "mapping_benchmark"};
  app.add_option("--frames", frames_n)->check(CLI::Range(1, 100000));
  app.add_option("--octomap-raw-frames", raw_frames)->check(CLI::Range(0, 100000));
  app.add_option("--sizes", sizes, "image sizes WxH, comma-separated")
      ->delimiter(',')
      ->check(CLI::Validator(
          [](std::string& t) {
            int w = 0, h = 0;
            return parseSize(t, &w, &h) ? std::string() : "'" + t + "' is no image size WxH (16..4096 px)";
          },
          "WxH"));
  app.add_option("--voxels", voxels, "voxel sizes [m], comma-separated")
      ->delimiter(',')
      ->check(snbv::cli::finiteIn(0.01, 1.0, "m"));
  app.add_option("--block", block)->check(CLI::IsMember({8, 16}));
  app.add_option("--repeat", repeat)->check(CLI::Range(1, 1000));
  app.add_option("--octomap", octomap_on, "1: run OctoMap too, 0: ours only");
  if (const auto status = snbv::cli::parse(app, argc, argv)) return *status;
  const Scene scene = furnishedRoom();
  const auto poses = roomPath(frames_n);
  std::printf(
      "mapping benchmark: furnished 10x10x2.5 m room, %d poses, D435-like 87x58 deg, 5 m, block %d^3\n",
      frames_n, block);
  std::printf(
      "ours = DepthIntegrator::integrate (TSDF + labels, one call per frame, one thread);\n"
      "OctoMap = OcTree::insertPointCloud of the same in-range points (cloud building not timed);\n"
      "OctoMap without discretize runs on the first %d frames only (it is slow).\n"
      "Times are the calling thread's CPU time per frame (the machine is shared); for ours, the\n"
      "least of %d runs per frame; the first run alone and wall clock below.\n\n",
      raw_frames, repeat);
  std::printf("%-8s %-7s | %-17s | %-17s | %-22s | %-9s %-9s\n", "image", "voxel", "ours med/p95 ms",
              "octo-disc med/p95", "octo-raw med/p95 (n)", "ours/disc", "ours/raw");

  for (const std::string& size : sizes) {
    int w = 0, h = 0;
    (void)parseSize(size, &w, &h);  // checked by the command line
    const PinholeIntrinsics k = d435Intrinsics(w, h);
    std::vector<RenderedFrame> frames;
    frames.reserve(poses.size());
    for (const auto& T : poses) frames.push_back(render(scene, k, T));
    for (const double voxel_m : voxels) {
      MappingConfig c;
      c.voxel_size_m = voxel_m;
      c.block_voxels = block;
      c.pool_blocks = voxel_m < 0.075 ? 16384 : 4096;
      c.max_image_width_px = w;
      c.max_image_height_px = h;
      // Ours runs `repeat` times over the whole sequence, each time into a fresh map; per
      // frame the least time is kept (the machine is shared; this removes interference,
      // not work). The first run's own figures are printed too.
      std::vector<double> ours_cpu(frames.size(), 1e30), ours_wall(frames.size(), 1e30), first_cpu;
      std::uint64_t updates = 0, visited = 0;
      MapStats st;
      for (int rep = 0; rep < repeat; ++rep) {
        auto map_r = SemanticTsdfMap::create(c);
        if (!map_r) {
          std::fprintf(stderr, "map: %s\n", std::string(map_r.error().message()).c_str());
          return 1;
        }
        auto map = std::move(map_r).value();
        auto integrator = std::move(DepthIntegrator::create(*map)).value();
        for (std::size_t fi = 0; fi < frames.size(); ++fi) {
          const RenderedFrame& f = frames[fi];
          const DepthImage d = f.depth();
          const LabelImage l = f.labels();
          const double c0 = threadCpuMs();
          const auto t0 = WallClock::now();
          const Status s = integrator->integrate(d, &l);
          const double wall = msSince(t0);
          const double cpu = threadCpuMs() - c0;
          ours_cpu[fi] = std::min(ours_cpu[fi], cpu);
          ours_wall[fi] = std::min(ours_wall[fi], wall);
          if (rep == 0) {
            first_cpu.push_back(cpu);
            updates += integrator->lastFrame().voxel_updates;
            visited += integrator->lastFrame().blocks_visited;
          }
          if (!s.isOk()) std::fprintf(stderr, "integrate: %s\n", std::string(s.message()).c_str());
        }
        st = map->stats();
      }
      std::vector<double> disc, raw;
      if (octomap_on) {
        octomap::OcTree tree(voxel_m);
        for (const RenderedFrame& f : frames) {
          const octomap::Pointcloud cloud = toCloud(f, 5.0f);
          const Eigen::Vector3d o = f.T_W_C.translation();
          const double c0 = threadCpuMs();
          tree.insertPointCloud(cloud, octomap::point3d(float(o.x()), float(o.y()), float(o.z())), 5.0, false,
                                true);
          disc.push_back(threadCpuMs() - c0);
        }
      }
      if (octomap_on) {
        octomap::OcTree tree(voxel_m);
        for (int i = 0; i < raw_frames && i < static_cast<int>(frames.size()); ++i) {
          const RenderedFrame& f = frames[static_cast<std::size_t>(i)];
          const octomap::Pointcloud cloud = toCloud(f, 5.0f);
          const Eigen::Vector3d o = f.T_W_C.translation();
          const double c0 = threadCpuMs();
          tree.insertPointCloud(cloud, octomap::point3d(float(o.x()), float(o.y()), float(o.z())), 5.0, false,
                                false);
          raw.push_back(threadCpuMs() - c0);
        }
      }
      const Figures a = summarize(ours_cpu), aw = summarize(ours_wall), a1 = summarize(first_cpu);
      const Figures b = summarize(disc), r = summarize(raw);
      char raw_col[64];
      std::snprintf(raw_col, sizeof raw_col, "%7.2f / %7.2f (%zu)", r.median_ms, r.p95_ms, r.frames);
      std::printf("%-8s %-7.2f | %7.2f / %7.2f | %7.2f / %7.2f | %-22s | %9.3f %9.4f\n", size.c_str(),
                  voxel_m, a.median_ms, a.p95_ms, b.median_ms, b.p95_ms, raw_col,
                  b.frames ? a.median_ms / b.median_ms : 0.0, r.frames ? a.median_ms / r.median_ms : 0.0);
      std::printf("         ours: first run %.2f / %.2f ms CPU; best-of-%d wall %.2f / %.2f ms\n",
                  a1.median_ms, a1.p95_ms, repeat, aw.median_ms, aw.p95_ms);
      std::printf(
          "         map: %zu blocks in use (pool %zu), %.3f M voxel updates/frame, %.0f blocks "
          "projected/frame, %llu refused\n",
          st.blocks_in_use, st.blocks_capacity, static_cast<double>(updates) / 1e6 / double(frames.size()),
          static_cast<double>(visited) / double(frames.size()),
          static_cast<unsigned long long>(st.blocks_refused));
    }
  }
  return 0;
}
