#include "sil_world.hpp"

#include <stdlib.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>

#include "snbv/sim_hil/mission_runner.hpp"

namespace snbv::testing {

std::unique_ptr<SilWorld> SilWorld::create(const SilWorldOptions& options, OnboardConfig& onboard,
                                           std::string& error) {
  std::unique_ptr<SilWorld> w(new SilWorld());
  w->options_ = options;
  auto scene = sim::loadScene(sim::scenePath(std::string(SNBV_SOURCE_DIR) + "/config/scenes", options.scene));
  if (!scene) {
    error = scene.error();
    return nullptr;
  }
  w->scene_ = std::move(scene).value();
  const double margin = onboard.planning.rrt.vehicle_radius_m + 0.15;
  for (int a = 0; a < 3; ++a) {
    const auto i = static_cast<std::size_t>(a);
    onboard.planning.bounds.min_m[i] = w->scene_.room_W.min()[a] + margin;
    onboard.planning.bounds.max_m[i] = w->scene_.room_W.max()[a] - margin;
  }
  onboard.planning.bounds.min_m[2] =
      std::max(onboard.planning.bounds.min_m[2], w->scene_.room_W.min().z() + 0.5);
  w->onboard_ = onboard;
  if (options.camera_rate_hz > 0.0) {
    sim::SimCameraConfig cc;
    cc.geometry = onboard.perception.camera;
    auto camera = sim::SimCamera::create(w->scene_, cc);
    if (!camera) {
      error = camera.error();
      return nullptr;
    }
    w->camera_ = std::move(camera).value();
    w->frame_ = w->camera_->makeFrame();
  }
  w->dynamics_ = std::make_unique<sim::VehicleDynamics>(sim::dynamicsFor(onboard), w->scene_.start_p_W,
                                                        w->scene_.start_yaw_rad, w->clock_.now());
  w->port_ = std::make_unique<sim::DynamicsPort>(*w->dynamics_);
  sim::AutopilotConfig ac;
  ac.node_id = onboard.link.autopilot_node_id;
  ac.companion_node_id = onboard.link.node_id;
  ac.airborne_start = true;
  if (options.autopilot_stream != nullptr) {
    if (options.px4) {
      ac.profile = sim::AutopilotProfile::kPx4;
      ac.auto_offboard_request = true;
    }
    w->autopilot_ =
        std::make_unique<sim::EmulatedAutopilot>(ac, *options.autopilot_stream, w->clock_, *w->port_);
    return w;
  }
  w->hub_ = std::make_unique<EmulatedBusHub>(options.socket_dir + "/hub");
  if (const Status s = w->hub_->open(); !s.isOk()) {
    error = "hub: " + std::string(s.message());
    return nullptr;
  }
  w->autopilot_port_ =
      std::make_unique<EmulatedBusPort>(w->clock_, w->hubPath(), options.socket_dir + "/autopilot");
  w->autopilot_ = std::make_unique<sim::EmulatedAutopilot>(ac, *w->autopilot_port_, w->clock_, *w->port_);
  return w;
}

SilWorld::~SilWorld() {
  stop();
}

std::string SilWorld::hubPath() const {
  return options_.socket_dir + "/hub";
}

bool SilWorld::start(FrameCallback on_frame) {
  if (hub_ && !hub_->start().isOk()) return false;
  if (autopilot_port_ && !autopilot_port_->open().isOk()) return false;
  on_frame_ = std::move(on_frame);
  running_.store(true);
  thread_ = std::thread([this] { loop(); });
  return true;
}

void SilWorld::stop() {
  if (running_.exchange(false)) {
    if (thread_.joinable()) thread_.join();
  }
  if (hub_) hub_->stop();
}

void SilWorld::loop() {
  const Duration step = fromSeconds(1.0 / options_.step_hz);
  const Duration frame_period =
      options_.camera_rate_hz > 0.0 ? fromSeconds(1.0 / options_.camera_rate_hz) : Duration::max();
  TimePoint next = clock_.now();
  TimePoint next_frame = next + std::chrono::milliseconds(200);
  while (running_.load()) {
    next += step;
    (void)clock_.waitUntil(next);
    const TimePoint now = clock_.now();
    if (now - next > step * 4) next = now;  // a late wake-up does not run a burst of steps
    dynamics_->advanceTo(now);
    if (const int m = requested_mode_.exchange(-1); m >= 0) {
      autopilot_->pilotSetMode(static_cast<sim::CopterMode>(m));
      if (static_cast<sim::CopterMode>(m) == sim::CopterMode::kGuided) {
        std::lock_guard lock(mode_mutex_);
        watching_ = true;
        seen_after_guided_ = false;
        accepted_at_guided_ = autopilot_->stats().setpoints_accepted;
        vehicle_at_guided_p_W_ = dynamics_->state().p_W_B;
      }
    }
    autopilot_->spinOnce();
    setpoints_.store(autopilot_->stats().setpoints_accepted);
    {
      std::lock_guard lock(mode_mutex_);
      if (watching_ && autopilot_->stats().setpoints_accepted > accepted_at_guided_) {
        watching_ = false;
        seen_after_guided_ = true;
        first_after_guided_p_W_ = port_->flown().p_W;
      }
    }
    if (camera_ && now >= next_frame) {
      next_frame += frame_period;
      if (now - next_frame > frame_period) next_frame = now + frame_period;
      frame_.frame_index = frames_.load();
      if (camera_->render(dynamics_->T_W_C(), now, frame_).isOk()) {
        frames_.fetch_add(1);
        if (on_frame_) on_frame_(frame_.depth, frame_.masks);
      }
    }
  }
}

bool SilWorld::firstSetpointAfterGuided(Eigen::Vector3d& vehicle_p_W, Eigen::Vector3d& setpoint_p_W) const {
  std::lock_guard lock(mode_mutex_);
  vehicle_p_W = vehicle_at_guided_p_W_;
  setpoint_p_W = first_after_guided_p_W_;
  return seen_after_guided_;
}

TempDir::TempDir() {
  std::string tmpl = (std::filesystem::temp_directory_path() / "snbvsvcXXXXXX").string();
  if (::mkdtemp(tmpl.data()) != nullptr) path_ = tmpl;
}

TempDir::~TempDir() {
  std::error_code ec;
  if (!path_.empty()) std::filesystem::remove_all(path_, ec);
}

std::size_t residentBytes() {
  FILE* f = std::fopen("/proc/self/statm", "r");
  if (f == nullptr) return 0;
  unsigned long size = 0, resident = 0;
  const int n = std::fscanf(f, "%lu %lu", &size, &resident);
  std::fclose(f);
  return n == 2 ? static_cast<std::size_t>(resident) * static_cast<std::size_t>(::sysconf(_SC_PAGESIZE)) : 0;
}

}  // namespace snbv::testing
