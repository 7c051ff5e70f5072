// snbv_sil world: the SIL world as a separate process, in real time, for an unchanged
// snbv_onboard started from its config files.
//
//  - scene, ray-cast camera (Embree), multirotor dynamics and collision monitor, the same
//    pieces the lockstep runner uses;
//  - camera frames out over DDS at the camera rate, as a RealSense driver and a segmentation
//    node publish them: depth (16UC1 mm by default) + camera info + instance masks on the
//    configured topics, stamped in system time (plus --stamp-offset and a uniform
//    --stamp-jitter), with no pose: the onboard poses each frame from the autopilot's stream;
//  - the emulated autopilot's clock (time_boot_ms, TIMESYNC) offset by
//    --autopilot-clock-offset and drifting --autopilot-drift-ppm from this machine's;
//  - the emulated autopilot on the emulated CAN bus: this process runs the bus hub at the
//    onboard configuration's `link.emulated_bus` and the autopilot's port beside it, so
//    the onboard's link connects to it exactly as on the vehicle;
//  - privileged metrics (ground truth the onboard never sees): the time each target is
//    found, judged from the onboard's map mesh (rt/<prefix>/map_mesh, coloured by class)
//    against the scene's ground-truth ROI with the lockstep runner's rule (at least 5
//    surface points of the target's class inside its ROI), also the onboard's own claim
//    (rt/<prefix>/status); ROI progress from the mesh; path length, collisions, limits.
//    DIR/summary.json has the lockstep runner's keys (snbv::sim::toJson).

#include "world.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <random>
#include <string>
#include <string_view>
#include <thread>
#include <unordered_set>
#include <vector>

#include "mission_setup.hpp"
#include "snbv/common/system_time.hpp"
#include "snbv/dds/frames.hpp"
#include "snbv/dds/telemetry.hpp"
#include "snbv/firmware_bridge/emulated_bus.hpp"
#include "snbv/mapping/mesh.hpp"
#include "snbv/service/config_schema.hpp"
#include "snbv/sim_autopilot/dynamics_port.hpp"
#include "snbv/sim_autopilot/emulated_autopilot.hpp"
#include "snbv/sim_hil/camera.hpp"
#include "snbv/sim_hil/collision.hpp"
#include "snbv/sim_hil/ground_truth.hpp"
#include "snbv/sim_hil/mission_runner.hpp"
#include "snbv/sim_hil/mission_schema.hpp"
#include "snbv/sim_hil/scene.hpp"
#include "snbv/sim_hil/vehicle_dynamics.hpp"
#include "snbv/version/cli.hpp"

namespace {

constexpr int kExitSetup = 1;
constexpr int kExitBadConfig = 2;
constexpr int kExitCollided = 3;
constexpr int kExitNotFound = 5;

volatile std::sig_atomic_t g_stop = 0;
void onSignal(int) {
  g_stop = 1;
}

int usage(const std::string& what) {
  return snbv::cli::usage("snbv_sil world", what);
}

/// Privileged bookkeeping of one target.
struct TargetTrack {
  snbv::sim::TargetTruth truth;
  std::vector<Eigen::Vector3i> roi_surface;  ///< ground-truth surface voxels of the ROI (indices)
  double found_mesh_s = -1.0;                ///< the map mesh shows it (privileged judgement)
  double found_claim_s = -1.0;               ///< the onboard says so, with an estimate inside the ROI
  double roi_progress = 0.0;
};

struct VoxelHash {
  std::size_t operator()(const Eigen::Vector3i& v) const noexcept {
    return static_cast<std::size_t>(v.x()) * 73856093u ^ static_cast<std::size_t>(v.y()) * 19349663u ^
           static_cast<std::size_t>(v.z()) * 83492791u;
  }
};

Eigen::Vector3i voxelOf(const Eigen::Vector3d& p, double vs) {
  return {static_cast<int>(std::floor(p.x() / vs)), static_cast<int>(std::floor(p.y() / vs)),
          static_cast<int>(std::floor(p.z() / vs))};
}

}  // namespace

int worldCommand(int argc, char** argv) {
  std::string mission_path, seed, duration, out_dir = "results";
  snbv::dds::DdsConfig dds;
  double camera_rate_hz = 5.0;
  double control_rate_hz = 50.0;
  double wait_onboard_s = 30.0;
  double stamp_offset_s = 0.0;
  double stamp_jitter_s = 0.002;
  double autopilot_clock_offset_s = 20.0;
  double autopilot_drift_ppm = 30.0;
  dds.depth_encoding = snbv::dds::DepthEncoding::k16UC1;  // as realsense2_camera
  std::optional<std::int64_t> seed_n;
  std::string depth_encoding = "16UC1";
  CLI::App app{"the SIL world as its own process", "snbv_sil world"};
  app.add_option("--mission", mission_path);
  app.add_option("--seed", seed_n);
  app.add_option("--duration", duration)->check(snbv::cli::finiteIn(0.0, 1e9, "s"));
  app.add_option("--out", out_dir);
  app.add_option("--dds-domain", dds.domain_id)->check(CLI::Range(0, 232));
  app.add_option("--topic-prefix", dds.topic_prefix);
  app.add_option("--camera-rate", camera_rate_hz)->check(snbv::cli::finiteIn(0.0, 60.0, "Hz"));
  app.add_option("--stamp-offset", stamp_offset_s)->check(snbv::cli::finiteIn(-10.0, 10.0, "s"));
  app.add_option("--stamp-jitter", stamp_jitter_s)->check(snbv::cli::finiteIn(0.0, 0.1, "s"));
  app.add_option("--autopilot-clock-offset", autopilot_clock_offset_s, "its time since boot at start")
      ->check(snbv::cli::finiteIn(0.0, 1e6, "s"));
  app.add_option("--autopilot-drift-ppm", autopilot_drift_ppm)->check(snbv::cli::finiteIn(-1000.0, 1000.0));
  app.add_option("--depth-encoding", depth_encoding)->check(CLI::IsMember({"16UC1", "32FC1"}));
  app.add_option("--wait-onboard", wait_onboard_s)->check(snbv::cli::finiteIn(0.0, 3600.0, "s"));
  if (const auto status = snbv::cli::parse(app, argc - 1, argv + 1)) return *status;
  if (seed_n) seed = std::to_string(*seed_n);
  dds.depth_encoding =
      depth_encoding == "32FC1" ? snbv::dds::DepthEncoding::k32FC1 : snbv::dds::DepthEncoding::k16UC1;
  if (mission_path.empty()) return usage("world needs --mission FILE");
  if (!(camera_rate_hz > 0.0 && camera_rate_hz <= 60.0)) return usage("--camera-rate must be in (0, 60] Hz");
  if (dds.domain_id < 0 || dds.domain_id > 232) return usage("--dds-domain must be in 0..232");

  // The mission, its onboard configuration and scene: loaded and checked as `mission` does.
  MissionSetup setup;
  if (const int status = loadMissionSetup(mission_path, {"", seed, duration}, /*planner_file=*/false, &setup);
      status != 0) {
    return status;
  }
  const snbv::sim::MissionConfig& m = setup.mission;
  const snbv::OnboardConfig& onboard = setup.onboard;
  if (onboard.link.transport != snbv::LinkTransportKind::kEmulated) {
    std::fprintf(stderr, "snbv_sil world: %s: link.transport must be 'emulated' (the world runs the bus)\n",
                 setup.onboard_path.c_str());
    return kExitBadConfig;
  }
  const snbv::sim::Scene& scene = setup.scene;

  // The world: camera, dynamics, collisions, ground truth.
  auto camera_r =
      snbv::sim::SimCamera::create(scene, snbv::sim::cameraConfigFor(m, onboard.perception.camera));
  if (!camera_r) {
    std::fprintf(stderr, "snbv_sil world: camera: %s\n", camera_r.error().c_str());
    return kExitSetup;
  }
  snbv::sim::SimCamera& camera = *camera_r.value();
  snbv::sim::SimFrame frame = camera.makeFrame();
  snbv::SteadyClock clock;
  const snbv::TimePoint t0 = clock.now();
  snbv::sim::VehicleDynamics vehicle(snbv::sim::dynamicsFor(onboard), scene.start_p_W, scene.start_yaw_rad,
                                     t0);
  snbv::sim::CollisionMonitor collisions(scene, onboard.planning.rrt.vehicle_radius_m * 0.5);
  const double vs = onboard.mapping.voxel_size_m;
  auto gt_r = snbv::sim::voxelise(scene, vs);
  if (!gt_r) {
    std::fprintf(stderr, "snbv_sil world: ground truth: %s\n", gt_r.error().c_str());
    return kExitSetup;
  }
  const snbv::sim::GroundTruthVoxels& gt = gt_r.value();
  std::vector<TargetTrack> targets;
  for (std::size_t k = 0; k < m.targets.size(); ++k) {
    const auto id = snbv::classId(m.targets[k]);
    if (!id) {
      std::fprintf(stderr, "snbv_sil world: unknown target class '%s'\n", m.targets[k].c_str());
      return kExitBadConfig;
    }
    TargetTrack tt;
    // The k-th target is the scene's first unused truth entry of that class (as in lockstep).
    for (const auto& truth : scene.truth) {
      bool used = false;
      for (const auto& o : targets) used = used || o.truth.object == truth.object;
      if (truth.class_id == *id && !used) {
        tt.truth = truth;
        break;
      }
    }
    const std::size_t bit = std::min(k, snbv::sim::GroundTruthVoxels::kMaxTargets - 1);
    for (int z = 0; z < gt.dims.z(); ++z)
      for (int y = 0; y < gt.dims.y(); ++y)
        for (int x = 0; x < gt.dims.x(); ++x) {
          const std::size_t i = gt.index(x, y, z);
          if (gt.state[i] == snbv::sim::VoxelTruth::kSurface &&
              ((static_cast<unsigned>(gt.roi_bits[i]) >> bit) & 1u) != 0) {
            tt.roi_surface.push_back(voxelOf(gt.centre(x, y, z), vs));
          }
        }
    targets.push_back(std::move(tt));
  }

  // The emulated CAN bus (hub at the onboard's configured path) and the autopilot on it.
  const std::string hub_path = onboard.link.emulated_bus;
  snbv::EmulatedBusHub hub(hub_path);
  snbv::EmulatedBusPort autopilot_port(clock, hub_path, hub_path + ".autopilot");
  if (const auto s = hub.open(); !s.isOk()) {
    std::fprintf(stderr, "snbv_sil world: emulated CAN hub at %s: %s\n", hub_path.c_str(),
                 std::string(s.message()).c_str());
    return kExitSetup;
  }
  if (const auto s = autopilot_port.open(); !s.isOk()) {
    std::fprintf(stderr, "snbv_sil world: autopilot port: %s\n", std::string(s.message()).c_str());
    return kExitSetup;
  }
  autopilot_port.setLockstepHub(&hub);
  snbv::sim::DynamicsPort port(vehicle, scene.room_W.min().z());
  snbv::sim::AutopilotConfig ac;
  ac.node_id = onboard.link.autopilot_node_id;
  ac.companion_node_id = onboard.link.node_id;
  ac.serial_id = onboard.link.serial_id;
  ac.sysid = onboard.link.autopilot_sysid;
  ac.compid = onboard.link.autopilot_compid;
  ac.companion_sysid = onboard.link.mavlink_sysid;
  ac.companion_compid = onboard.link.mavlink_compid;
  ac.ground_z_m = scene.room_W.min().z();
  ac.airborne_start = true;  // missions start hovering at the scene's start pose
  ac.boot_clock_offset_s = autopilot_clock_offset_s;
  ac.clock_drift_ppm = autopilot_drift_ppm;
  snbv::sim::EmulatedAutopilot autopilot(ac, autopilot_port, clock, port);

  // DDS: frames out as a camera driver on the companion publishes them (on the onboard's
  // camera domain, local only unless its dds.camera_input says otherwise), the onboard's
  // telemetry in (for the privileged metrics).
  dds.camera_input = onboard.dds.camera_input;
  dds.qos =
      onboard.dds.qos;  // a reader and a writer must agree (a transient_local reader needs such a writer)
  auto participant = snbv::dds::Participant::create(dds);
  auto camera_participant = snbv::dds::Participant::createCameraInput(dds);
  if (!participant || !camera_participant) {
    std::fprintf(stderr, "snbv_sil world: %s\n",
                 (participant ? camera_participant.error() : participant.error()).c_str());
    return kExitSetup;
  }
  snbv::SystemTimeMap system_time(clock);
  auto frames_out = snbv::dds::FramePublisher::create(*camera_participant.value(), &system_time);
  std::mt19937 stamp_rng(static_cast<std::uint32_t>(m.seed));
  std::uniform_real_distribution<double> jitter(-stamp_jitter_s, stamp_jitter_s);
  auto telemetry_in = snbv::dds::TelemetrySubscriber::create(*participant.value());
  if (!frames_out || !telemetry_in) {
    std::fprintf(stderr, "snbv_sil world: %s\n",
                 (frames_out ? telemetry_in.error() : frames_out.error()).c_str());
    return kExitSetup;
  }

  std::printf("snbv_sil world: mission '%s', scene %s (%zu objects), targets", m.name.c_str(),
              m.scene.c_str(), scene.objects.size());
  for (const auto& t : m.targets) std::printf(" %s", t.c_str());
  std::printf(
      "\n  real time for %.0f s; camera %dx%d at %.1f Hz on DDS domain %d%s (%s, %s, %s), stamps in system "
      "time %+.3f s ± %.3f s; autopilot clock %+.1f s, %.0f ppm\n",
      m.duration_s, onboard.perception.camera.depth_width_px, onboard.perception.camera.depth_height_px,
      camera_rate_hz, dds.camera_input.local_only ? dds.camera_input.domain_id : dds.domain_id,
      dds.camera_input.local_only ? (" on " + dds.camera_input.interface + " only").c_str() : "",
      dds.depth_topic.c_str(), dds.camera_info_topic.c_str(), dds.masks_topic.c_str(), stamp_offset_s,
      stamp_jitter_s, autopilot_clock_offset_s, autopilot_drift_ppm);
  std::printf("  emulated CAN hub %s, autopilot node %d, companion node %d\n", hub_path.c_str(), ac.node_id,
              ac.companion_node_id);
  std::fflush(stdout);
  std::signal(SIGINT, onSignal);
  std::signal(SIGTERM, onSignal);

  // Wait (bounded) for the onboard side to subscribe, so its first frames are not lost;
  // the autopilot and the bus run meanwhile (the vehicle hovers).
  const auto control_period =
      std::chrono::duration_cast<snbv::Duration>(std::chrono::duration<double>(1.0 / control_rate_hz));
  const auto camera_period =
      std::chrono::duration_cast<snbv::Duration>(std::chrono::duration<double>(1.0 / camera_rate_hz));
  const auto spin = [&](snbv::TimePoint now) {
    (void)hub.pump();
    autopilot.spinOnce();
    (void)hub.pump();
    vehicle.advanceTo(now);
  };
  {
    const snbv::TimePoint until = clock.now() + snbv::fromSeconds(wait_onboard_s);
    snbv::TimePoint next = clock.now();
    // The autopilot is not spun yet: its companion watchdog starts at its first spin.
    while (g_stop == 0 && frames_out.value()->matchedReaders() == 0 && clock.now() < until) {
      (void)hub.pump();
      vehicle.advanceTo(clock.now());
      next += control_period;
      std::this_thread::sleep_until(std::chrono::steady_clock::time_point(next.time_since_epoch()));
    }
  }

  // The real-time loop: control ticks at control_rate_hz, a frame every camera period.
  const snbv::TimePoint start = clock.now();
  snbv::TimePoint next_tick = start;
  snbv::TimePoint next_frame = start;
  double next_progress_s = 5.0;
  double path_m = 0.0;
  Eigen::Vector3d last_p = vehicle.state().p_W_B;
  std::uint64_t frames = 0;
  std::uint64_t late_ticks = 0;
  std::string last_mode = "?";
  const auto elapsed = [&](snbv::TimePoint t) { return snbv::toSeconds(t - start); };

  std::uint64_t meshes_judged = 0;
  const auto judge = [&](double t) {
    const auto& status = telemetry_in.value()->status();
    const auto& mesh = telemetry_in.value()->mesh();
    if (status) last_mode = status->mode;
    for (std::size_t k = 0; k < targets.size(); ++k) {
      TargetTrack& tt = targets[k];
      if (status && k < status->target_state.size() && tt.found_claim_s < 0.0 &&
          status->target_state[k] >= snbv::dds::TargetState::kFound && k < status->target_p_W.size() &&
          tt.truth.roi_W.contains(status->target_p_W[k])) {
        tt.found_claim_s = t;
      }
    }
    // The mesh part only when a new mesh came (it is O(vertices + ROI voxels)).
    if (!mesh || telemetry_in.value()->stats().meshes == meshes_judged) return;
    meshes_judged = telemetry_in.value()->stats().meshes;
    std::unordered_set<Eigen::Vector3i, VoxelHash> surface;
    surface.reserve(mesh->vertices_W.size());
    for (const auto& v : mesh->vertices_W) surface.insert(voxelOf(v.cast<double>(), vs));
    for (TargetTrack& tt : targets) {
      if (tt.found_mesh_s < 0.0 && mesh->colours.size() == mesh->vertices_W.size()) {
        const auto c = snbv::mapping::classColour(tt.truth.class_id);
        std::size_t hits = 0;
        for (std::size_t i = 0; i < mesh->vertices_W.size(); ++i) {
          const auto& rgba = mesh->colours[i];
          const auto q = [](float x) { return static_cast<int>(std::lround(x * 255.0f)); };
          if (q(rgba[0]) == c[0] && q(rgba[1]) == c[1] && q(rgba[2]) == c[2] &&
              tt.truth.roi_W.contains(mesh->vertices_W[i].cast<double>())) {
            ++hits;
          }
        }
        if (hits >= 5) tt.found_mesh_s = t;
      }
      std::size_t seen = 0;
      for (const auto& v : tt.roi_surface) {
        bool near = false;
        for (int dz = -1; dz <= 1 && !near; ++dz)
          for (int dy = -1; dy <= 1 && !near; ++dy)
            for (int dx = -1; dx <= 1 && !near; ++dx)
              near = surface.count(v + Eigen::Vector3i(dx, dy, dz)) > 0;
        seen += near ? 1u : 0u;
      }
      tt.roi_progress = tt.roi_surface.empty()
                            ? 0.0
                            : static_cast<double>(seen) / static_cast<double>(tt.roi_surface.size());
    }
  };

  while (g_stop == 0) {
    const snbv::TimePoint now = clock.now();
    const double t = elapsed(now);
    if (t >= m.duration_s) break;
    spin(now);
    const snbv::VehicleState& s = vehicle.state();
    path_m += (s.p_W_B - last_p).norm();
    last_p = s.p_W_B;
    (void)collisions.check(now, s.p_W_B, s.v_W);

    if (now >= next_frame) {
      next_frame += camera_period;
      if (next_frame < now) next_frame = now + camera_period;  // late: skip, do not burst
      frame.frame_index = frames;
      if (camera.render(vehicle.T_W_C(), now, frame).isOk()) {
        // No pose on the wire: the onboard takes it from the autopilot's stream at the stamp.
        (void)system_time.refresh();
        const snbv::TimePoint wire =
            system_time.toSystem(now) + snbv::fromSeconds(stamp_offset_s + jitter(stamp_rng));
        (void)frames_out.value()->publishAt(frame.depth, frame.masks, wire);
        ++frames;
      }
    }
    if (telemetry_in.value()->poll() > 0) judge(t);
    if (t >= next_progress_s) {
      next_progress_s += 5.0;
      std::printf("  t %6.1f s  pos (%.2f %.2f %.2f)  onboard mode %-11s frames %llu  link %s  found", t,
                  s.p_W_B.x(), s.p_W_B.y(), s.p_W_B.z(), last_mode.c_str(),
                  static_cast<unsigned long long>(frames),
                  autopilot.companionIdentified() ? "up" : "waiting");
      for (const auto& tt : targets)
        std::printf(" %s", tt.found_mesh_s >= 0.0 || tt.found_claim_s >= 0.0 ? "yes" : "no");
      std::printf("\n");
      std::fflush(stdout);
    }
    if (last_mode == "done") break;

    next_tick += control_period;
    if (next_tick < clock.now()) {
      ++late_ticks;
      next_tick = clock.now();
    }
    std::this_thread::sleep_until(std::chrono::steady_clock::time_point(next_tick.time_since_epoch()));
  }
  const double t_end = elapsed(clock.now());
  (void)telemetry_in.value()->poll();
  judge(t_end);

  snbv::sim::MissionSummary sum;
  sum.mission = m.name;
  sum.planner = snbv::sim::toString(m.planner);
  sum.seed = m.seed;
  sum.sim_time_s = t_end;
  sum.completed = last_mode == "done";
  sum.targets = targets.size();
  for (const auto& tt : targets) {
    const double found = tt.found_mesh_s >= 0.0 ? tt.found_mesh_s : tt.found_claim_s;
    sum.targets_found += found >= 0.0 ? 1u : 0u;
    sum.time_to_detection_s.push_back(found);
    sum.time_to_termination_s.push_back(-1.0);  // the onboard's planning events are not seen from here
    sum.final_roi_progress.push_back(tt.roi_progress);
    sum.final_roi_to_full_volume.push_back(-1.0);  // needs the onboard's whole map
  }
  sum.path_length_m = path_m;
  sum.plans = telemetry_in.value()->status() ? telemetry_in.value()->status()->plans : 0;
  sum.collisions = collisions.eventCount();
  sum.collision_events =
      snbv::sim::collisionRecords(scene, collisions);  // no plan here: the onboard side flies it
  sum.limits_exceeded = vehicle.limits().exceeded();
  sum.max_speed_mps = vehicle.limits().max_speed_mps;
  sum.max_acceleration_mps2 = vehicle.limits().max_acceleration_mps2;
  sum.max_yaw_rate_radps = vehicle.limits().max_yaw_rate_radps;
  if (!out_dir.empty()) {
    std::filesystem::create_directories(out_dir);
    std::ofstream(out_dir + "/summary.json") << snbv::sim::toJson(sum) << "\n";
  }
  const auto& ps = frames_out.value()->stats();
  const auto& ts = telemetry_in.value()->stats();
  std::printf("\nworld %s after %.1f s: %zu/%zu targets found, path %.1f m, %zu collisions%s\n",
              g_stop != 0 ? "stopped" : (sum.completed ? "completed" : "ended"), t_end, sum.targets_found,
              sum.targets, sum.path_length_m, sum.collisions, sum.limits_exceeded ? ", limits exceeded" : "");
  for (std::size_t k = 0; k < targets.size(); ++k) {
    std::printf(
        "  target %zu (%s): found in the map mesh at %.1f s, claimed by the onboard at %.1f s, ROI progress "
        "%.3f\n",
        k + 1, m.targets[k].c_str(), targets[k].found_mesh_s, targets[k].found_claim_s,
        targets[k].roi_progress);
  }
  std::printf(
      "  frames %llu published (%llu write failures), control ticks late %llu; onboard telemetry: %llu "
      "status, "
      "%llu mesh, %llu pose; autopilot: %llu setpoints accepted, companion %s\n",
      static_cast<unsigned long long>(ps.frames), static_cast<unsigned long long>(ps.write_failures),
      static_cast<unsigned long long>(late_ticks), static_cast<unsigned long long>(ts.statuses),
      static_cast<unsigned long long>(ts.meshes), static_cast<unsigned long long>(ts.poses),
      static_cast<unsigned long long>(autopilot.stats().setpoints_accepted),
      autopilot.companionIdentified() ? "identified" : "never heard");
  if (!out_dir.empty()) std::printf("results in %s/summary.json\n", out_dir.c_str());
  if (sum.collisions > 0) return kExitCollided;
  return sum.targets_found == sum.targets ? 0 : kExitNotFound;
}
