#include "render.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "snbv/sim_hil/camera.hpp"
#include "snbv/sim_hil/images.hpp"
#include "snbv/sim_hil/scene.hpp"
#include "snbv/version/cli.hpp"

namespace {

using snbv::sim::Scene;
using snbv::sim::SimCamera;

Eigen::Isometry3d bodyPose(const Eigen::Vector3d& p, double yaw_rad) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  T.translation() = p;
  return T;
}

bool save(const std::string& path, const snbv::sim::RgbImage& img) {
  const snbv::Status s = snbv::sim::writePng(path, img);
  if (!s)
    std::fprintf(stderr, "snbv_sil: %s: %.*s\n", path.c_str(), static_cast<int>(s.message().size()),
                 s.message().data());
  else
    std::printf("  wrote %s (%dx%d)\n", path.c_str(), img.width_px, img.height_px);
  return s.isOk();
}

// A view of target 0 from 2.5 m: the free direction (of 24) in which the target covers the
// most RGB pixels.
Eigen::Isometry3d targetView(const Scene& scene, SimCamera& camera, snbv::sim::SimFrame& frame,
                             const Eigen::Isometry3d& T_B_C) {
  const auto& t = scene.truth.front();
  Eigen::Isometry3d best = bodyPose(scene.start_p_W, scene.start_yaw_rad) * T_B_C;
  std::size_t best_px = 0;
  for (int k = 0; k < 24; ++k) {
    const double a = 2.0 * 3.14159265358979 * k / 24.0;
    const Eigen::Vector3d p = t.p_W + Eigen::Vector3d(2.5 * std::cos(a), 2.5 * std::sin(a), 0.0);
    Eigen::Vector3d pos(p.x(), p.y(), std::min(1.4, scene.room_W.max().z() - 0.3));
    if (!scene.room_W.contains(pos)) continue;
    bool free = true;
    for (const auto& prim : scene.primitives) free = free && snbv::sim::signedDistance(prim, pos) > 0.35;
    if (!free) continue;
    const Eigen::Vector3d d = t.p_W - pos;
    const Eigen::Isometry3d T_W_C = bodyPose(pos, std::atan2(d.y(), d.x())) * T_B_C;
    if (!camera.render(T_W_C, snbv::TimePoint{}, frame)) continue;
    std::size_t px = 0;
    for (const auto o : frame.rgb_object)
      px += (o != 0 && scene.objects[o - 1u].instance_id == t.instance_id);
    if (px > best_px) {
      best_px = px;
      best = T_W_C;
    }
  }
  return best;
}

bool renderScene(const std::string& path, const std::string& out_dir, double m_per_px) {
  auto scene = snbv::sim::loadScene(path);
  if (!scene) {
    std::fprintf(stderr, "snbv_sil: %s\n", scene.error().c_str());
    return false;
  }
  snbv::sim::SimCameraConfig cc;
  cc.noise.depth = snbv::sim::DepthNoise::kNone;
  auto camera = SimCamera::create(scene.value(), cc);
  if (!camera) {
    std::fprintf(stderr, "snbv_sil: %s\n", camera.error().c_str());
    return false;
  }
  SimCamera& cam = *camera.value();
  const Scene& s = scene.value();
  std::printf("scene %s: %zu objects, %zu triangles, %zu targets\n", s.name.c_str(), s.objects.size(),
              s.triangles.size(), s.truth.size());
  const std::string base = (std::filesystem::path(out_dir) / s.name).string();
  bool ok = save(base + "_overview.png", snbv::sim::topDownOverview(s, cam, m_per_px));
  snbv::sim::SimFrame frame = cam.makeFrame();
  const Eigen::Isometry3d T_B_C = snbv::sim::cameraMount(Eigen::Vector3d(0.1, 0, 0), 10.0);
  struct View {
    const char* name;
    Eigen::Isometry3d T_W_C;
  };
  std::vector<View> views{{"start", bodyPose(s.start_p_W, s.start_yaw_rad) * T_B_C}};
  if (!s.truth.empty()) views.push_back({"target", targetView(s, cam, frame, T_B_C)});
  for (const auto& v : views) {
    if (!cam.render(v.T_W_C, snbv::TimePoint{}, frame)) return false;
    const auto& dk = cam.depthIntrinsics();
    const auto& rk = cam.rgbIntrinsics();
    ok = save(base + "_" + v.name + "_depth.png",
              snbv::sim::colourDepth(frame.depth_m.data(), dk.width_px, dk.height_px,
                                     cc.geometry.max_range_m)) &&
         ok;
    ok = save(base + "_" + v.name + "_labels.png",
              snbv::sim::colourObjects(s, frame.rgb_object.data(), rk.width_px, rk.height_px)) &&
         ok;
    ok = save(base + "_" + v.name + "_masks.png", snbv::sim::colourMasks(frame.masks)) && ok;
    std::printf("  %s view: %d instance masks\n", v.name, frame.masks.mask_count);
  }
  return ok;
}

}  // namespace

int renderCommand(int argc, char** argv) {
  std::string scene = "all";
  std::string scenes_dir = "config/scenes";
  std::string out_dir = "renders";
  double m_per_px = 0.02;
  CLI::App app{"PNG pictures of scenes", "snbv_sil render"};
  app.add_option("--scene", scene);
  app.add_option("--scenes", scenes_dir);
  app.add_option("--out", out_dir);
  app.add_option("--m-per-px", m_per_px)->check(snbv::cli::finiteIn(0.002, 1.0, "m"));
  if (const auto status = snbv::cli::parse(app, argc - 1, argv + 1)) return *status;
  std::vector<std::string> paths;
  if (scene == "all") {
    std::error_code ec;
    for (const auto& e : std::filesystem::directory_iterator(scenes_dir, ec)) {
      if (e.path().extension() == ".yaml") paths.push_back(e.path().string());
    }
    if (ec || paths.empty()) {
      std::fprintf(stderr, "snbv_sil: no scenes in '%s'\n", scenes_dir.c_str());
      return 2;
    }
    std::sort(paths.begin(), paths.end());
  } else {
    paths.push_back(snbv::sim::scenePath(scenes_dir, scene));
  }
  std::error_code ec;
  std::filesystem::create_directories(out_dir, ec);
  if (ec) {
    std::fprintf(stderr, "snbv_sil: cannot create '%s': %s\n", out_dir.c_str(), ec.message().c_str());
    return 2;
  }
  bool ok = true;
  for (const auto& p : paths) ok = renderScene(p, out_dir, m_per_px) && ok;
  return ok ? 0 : 2;
}
