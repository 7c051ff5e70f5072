#include "snbv/sim_hil/mission_runner.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <numeric>
#include <sstream>

#include "snbv/mapping/mesh.hpp"
#include "snbv/msgs/coco.hpp"
#include "snbv/service/pipeline.hpp"
#include "snbv/sim_autopilot/can_linked_vehicle.hpp"
#include "snbv/sim_hil/camera.hpp"
#include "snbv/sim_hil/collision.hpp"
#include "snbv/sim_hil/ground_truth.hpp"
#include "snbv/sim_hil/lockstep.hpp"
#include "snbv/sim_hil/plot_data.hpp"
#include "snbv/sim_hil/vehicle_dynamics.hpp"

namespace snbv::sim {

namespace {

nlohmann::ordered_json collisionJson(const std::vector<CollisionRecord>& events) {
  nlohmann::ordered_json out = nlohmann::ordered_json::array();
  for (const CollisionRecord& e : events) {
    out.push_back({{"t_s", e.t_s},
                   {"p_W", e.p_W},
                   {"v_W", e.v_W},
                   {"speed_mps", e.speed_mps},
                   {"object", e.object},
                   {"object_class", e.object_class},
                   {"part", e.part},
                   {"penetration_m", e.penetration_m},
                   {"plan", e.plan},
                   {"plan_t_s", e.plan_t_s},
                   {"segment", e.segment},
                   {"segment_from_W", e.segment_from_W},
                   {"segment_to_W", e.segment_to_W}});
  }
  return out;
}

double yawOf(const VehicleState& s) {
  const Eigen::Vector3d x = s.q_W_B * Eigen::Vector3d::UnitX();
  return std::atan2(x.y(), x.x());
}

double fraction(std::uint64_t part, std::uint64_t whole) {
  return whole == 0 ? 0.0 : static_cast<double>(part) / static_cast<double>(whole);
}

/// One target's ROI figures at one 1 Hz sample (README, summary.json and timeseries.csv).
struct RoiFigures {
  double progress = 0.0;          ///< OCCUPIED share of the ROI's ground-truth surface voxels
  double volume = 0.0;            ///< observed (FREE or OCCUPIED) share of the ROI's voxels
  double surface_coverage = 0.0;  ///< OCCUPIED share of the ROI's seeable surface voxels
  double to_full_volume = 0.0;    ///< observed voxels in the ROI over observed voxels in the map
  double to_full_surface = 0.0;   ///< OCCUPIED voxels in the ROI over OCCUPIED voxels in the map
};

/// Privileged measurements of one target (never handed to the onboard side).
struct TargetMetrics {
  TargetTruth truth;
  std::vector<Eigen::Vector3f> roi_surface_W;  ///< centres of the ROI's ground-truth surface voxels
  std::vector<Eigen::Vector3f> roi_seeable_W;  ///< of those, the ones seeable at all (seeableVoxels)
  double detected_at_s = -1.0;
  double acquisition_at_s = -1.0;
  double terminated_at_s = -1.0;
  RoiFigures now;                  ///< at the latest sample
  RoiFigures sum;                  ///< over the samples, for the means
  RoiFigures after_detection_60s;  ///< the first sample ≥ 60 s after detection
  bool has_after_detection_60s = false;
};

std::size_t occupiedAmong(const mapping::SemanticTsdfMap& map, const std::vector<Eigen::Vector3f>& points_W) {
  std::size_t n = 0;
  for (const auto& p : points_W) n += map.stateAt(p) == mapping::VoxelState::kOccupied ? 1u : 0u;
  return n;
}

/// How many of `points_W` (ground-truth surface voxel centres) the map holds as surface:
/// OCCUPIED at the voxel or at one of its six face neighbours. The ground truth marks
/// every voxel a primitive's surface touches (often two layers), the TSDF only the voxels
/// within its one-voxel surface band along the rays, so a surface seen at a slant is
/// reconstructed one voxel off; counted exactly, coverage could not pass about 0.3.
std::size_t surfaceAmong(const mapping::SemanticTsdfMap& map, const std::vector<Eigen::Vector3f>& points_W) {
  const float v = static_cast<float>(map.voxelSize());
  static const Eigen::Vector3f kSteps[] = {{0, 0, 0},  {1, 0, 0}, {-1, 0, 0}, {0, 1, 0},
                                           {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  std::size_t n = 0;
  for (const auto& p : points_W) {
    bool held = false;
    for (const Eigen::Vector3f& d : kSteps)
      held = held || map.stateAt(p + v * d) == mapping::VoxelState::kOccupied;
    n += held ? 1u : 0u;
  }
  return n;
}

/// The figures of `tm` on the current map; `all` is the whole map's state counts.
RoiFigures roiFigures(const mapping::SemanticTsdfMap& map, const mapping::StateCounts& all,
                      const TargetMetrics& tm) {
  const mapping::Aabb roi{tm.truth.roi_W.min().cast<float>(), tm.truth.roi_W.max().cast<float>()};
  const mapping::StateCounts in_roi = map.countStates(roi);
  RoiFigures f;
  f.progress = fraction(occupiedAmong(map, tm.roi_surface_W), tm.roi_surface_W.size());
  f.volume = fraction(in_roi.observed(), in_roi.observed() + in_roi.unknown);
  f.surface_coverage = fraction(surfaceAmong(map, tm.roi_seeable_W), tm.roi_seeable_W.size());
  f.to_full_volume = fraction(in_roi.observed(), all.observed());
  f.to_full_surface = fraction(in_roi.occupied, all.occupied);
  return f;
}

void accumulate(RoiFigures* sum, const RoiFigures& f) {
  sum->progress += f.progress;
  sum->volume += f.volume;
  sum->surface_coverage += f.surface_coverage;
  sum->to_full_volume += f.to_full_volume;
  sum->to_full_surface += f.to_full_surface;
}

/// Detected: the map holds ≥ 5 confident, OCCUPIED voxels of the target's class in its ROI.
bool detectedInMap(const mapping::SemanticTsdfMap& map, const TargetTruth& truth) {
  std::size_t hits = 0;
  const Eigen::AlignedBox3f box = truth.roi_W.cast<float>();
  map.forEachVoxelOfClass(
      truth.class_id, 0.5f,
      [&](const mapping::GridIndex& v, const mapping::TsdfVoxel& tsdf, const mapping::LabelVoxel&) {
        if (map.stateOf(tsdf) == mapping::VoxelState::kOccupied && box.contains(map.voxelCenter(v))) ++hits;
      });
  return hits >= 5;
}

/// One selected view (b_1 of the chosen branch), for DIR/views.csv and the plots.
struct ViewRecord {
  double t_s = 0.0;
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();
  double yaw_rad = 0.0;
  bool acquisition = false;       ///< chosen with K = 0
  std::size_t target = 0;         ///< the target the directivity is measured against
  double directivity = 0.0;       ///< eq. 9; NaN when the view is on the target's position
  bool after_detection = false;   ///< selected after the target was first detected
  std::size_t target_voxels = 0;  ///< |L_tgt| after the plan
  planning::SemanticTerms terms;  ///< S_unknown, S_refine, S_surround of the chosen branch
};

/// The onboard pipeline as the lockstep loop sees it, plus the bookkeeping of the metrics
/// that depend on planning events (directivity of selected views, termination times).
class OnboardAdapter final : public OnboardSide {
 public:
  OnboardAdapter(OnboardPipeline& pipeline, const OnboardConfig& onboard, std::vector<TargetMetrics>& targets,
                 double compute_time_scale, const Clock& planner_clock)
      : pipeline_(pipeline),
        onboard_(onboard),
        targets_(targets),
        compute_time_scale_(compute_time_scale),
        planner_clock_(planner_clock) {}

  void onFrame(const SimFrame& frame, const VehicleState&) override {
    (void)pipeline_.ingest(frame.depth, frame.masks);
  }
  Setpoint onControl(const VehicleState& state) override {
    if (has_last_) path_m_ += (state.p_W_B - last_p_).norm();
    last_p_ = state.p_W_B;
    has_last_ = true;
    state_ = state;
    return pipeline_.setpoint(state.stamp, state);
  }
  bool planDue(TimePoint now) override { return !done_ && now >= retry_at_ && pipeline_.trajectoryDone(now); }
  void plan(TimePoint now) override {
    // rrt.max_time_s bounds the charged time: CPU time × compute_time_scale (none when
    // compute is not charged: deterministic runs evaluate every view).
    const Deadline deadline =
        compute_time_scale_ <= 0.0
            ? Deadline::never()
            : Deadline::after(planner_clock_,
                              fromSeconds(onboard_.planning.rrt.max_time_s / compute_time_scale_));
    const planning::PlanResult& r = pipeline_.plan(state_, deadline);
    plan_times_s_.push_back(r.timings.total_s);
    planned_ = r.trajectory;  // flown from planReady(): the collision record's context
    // A plan that found nothing to fly holds; try again a little later, not every tick.
    if (r.trajectory.duration_s() <= 0.0) retry_at_ = now + std::chrono::milliseconds(500);
    mode_ = r.mode;
    target_index_ = r.target_index;
    const double t = toSeconds(now);
    if ((r.event == planning::StrategyEvent::kTargetAcquired ||
         r.event == planning::StrategyEvent::kMissionDone) &&
        r.target_index > 0 && r.target_index - 1 < targets_.size()) {
      targets_[r.target_index - 1].terminated_at_s = t;
    }
    if (r.mode == planning::Mode::kDone) done_ = true;
    if (r.mode == planning::Mode::kAcquisition && r.target_index < targets_.size() &&
        targets_[r.target_index].acquisition_at_s < 0.0) {
      targets_[r.target_index].acquisition_at_s = t;
    }
    // Perspective directivity of the selected view (eqs. 8–9): the camera's optical axis
    // (level camera: pitch 0) against the direction to the pursued target.
    if (!r.trajectory.empty() && r.trajectory.duration_s() > 0.0 && !targets_.empty()) {
      ViewRecord v;
      v.t_s = t;
      v.p_W = r.goal.p_W;
      v.yaw_rad = r.goal.yaw_rad;
      v.acquisition = !r.search_mode;
      v.target = std::min(pursuedTarget(), targets_.size() - 1);
      v.target_voxels = r.target_voxels;
      v.terms = r.best_terms;
      v.directivity = directivity(r.goal.p_W, r.goal.yaw_rad, targets_[v.target].truth.p_W);
      v.after_detection = targets_[v.target].detected_at_s >= 0.0;
      views_.push_back(v);
    }
  }
  void planReady(TimePoint now) override {
    pipeline_.activate(now);
    flying_ = planned_;
    if (collisions_ != nullptr) {
      collisions_->setContext({static_cast<std::int64_t>(plan_times_s_.size()) - 1, now,
                               flying_.empty() || flying_.duration_s() <= 0.0 ? nullptr : &flying_});
    }
  }
  /// Each collision event is recorded with the plan being flown (summary.json).
  void recordCollisionsIn(CollisionMonitor* monitor) noexcept { collisions_ = monitor; }

  /// The target the planner is after: S-NBV's k; for a baseline, the first not yet detected.
  [[nodiscard]] std::size_t pursuedTarget() const {
    if (onboard_.planning.kind == snbv::PlannerKind::kSnbv) return target_index_;
    for (std::size_t k = 0; k < targets_.size(); ++k) {
      if (targets_[k].detected_at_s < 0.0) return k;
    }
    return targets_.empty() ? 0 : targets_.size() - 1;
  }

  bool done_ = false;
  planning::Mode mode_ = planning::Mode::kSearch;
  std::size_t target_index_ = 0;
  double path_m_ = 0.0;
  std::vector<double> plan_times_s_;
  std::vector<ViewRecord> views_;
  VehicleState state_;

 private:
  CollisionMonitor* collisions_ = nullptr;
  planning::Trajectory planned_;  // the last plan's trajectory
  planning::Trajectory flying_;   // the one flown (the monitor's context points here)
  OnboardPipeline& pipeline_;
  const OnboardConfig& onboard_;
  std::vector<TargetMetrics>& targets_;
  double compute_time_scale_;
  const Clock& planner_clock_;  // CPU time of the lockstep thread, which plans
  Eigen::Vector3d last_p_ = Eigen::Vector3d::Zero();
  bool has_last_ = false;
  TimePoint retry_at_{};
};

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<std::size_t>(q * static_cast<double>(v.size() - 1) + 0.5))];
}

const char* modeName(planning::Mode m) {
  switch (m) {
    case planning::Mode::kSearch: return "search";
    case planning::Mode::kAcquisition: return "acquisition";
    case planning::Mode::kDone: return "done";
  }
  return "?";
}

}  // namespace

BoundsConfig flightBounds(const Scene& scene, double vehicle_radius_m) {
  BoundsConfig b;
  const double margin = vehicle_radius_m + 0.15;
  for (int a = 0; a < 3; ++a) {
    const auto i = static_cast<std::size_t>(a);
    b.min_m[i] = scene.room_W.min()[a] + margin;
    b.max_m[i] = scene.room_W.max()[a] - margin;
  }
  b.min_m[2] = std::max(b.min_m[2], scene.room_W.min().z() + 0.5);
  return b;
}

void applyPlanner(PlannerKind planner, OnboardConfig* onboard) noexcept {
  switch (planner) {
    case PlannerKind::kSnbv: onboard->planning.kind = snbv::PlannerKind::kSnbv; break;
    case PlannerKind::kSnbvRandomYaw:
      onboard->planning.kind = snbv::PlannerKind::kSnbv;
      onboard->planning.yaw.choose = false;
      break;
    case PlannerKind::kRhNbv: onboard->planning.kind = snbv::PlannerKind::kRhNbv; break;
    case PlannerKind::kFrontier: onboard->planning.kind = snbv::PlannerKind::kFrontier; break;
  }
}

double directivity(const Eigen::Vector3d& p_W, double yaw_rad, const Eigen::Vector3d& target_W) noexcept {
  const Eigen::Vector3d o_cam(std::cos(yaw_rad), std::sin(yaw_rad), 0.0);  // level camera: pitch 0
  const Eigen::Vector3d to = target_W - p_W;
  return to.norm() > 1e-6 ? o_cam.dot(to.normalized()) : std::numeric_limits<double>::quiet_NaN();
}

DirectivityStats directivityStats(const std::vector<double>& values) {
  DirectivityStats d;
  double sum = 0.0;
  for (const double x : values) {
    if (std::isnan(x)) continue;
    sum += x;
    ++d.count;
    d.histogram[x < -0.5 ? 0 : x < 0.0 ? 1 : x < 0.5 ? 2 : 3]++;
  }
  if (d.count == 0) return d;
  d.mean = sum / static_cast<double>(d.count);
  double var = 0.0;
  for (const double x : values) {
    if (!std::isnan(x)) var += (x - d.mean) * (x - d.mean);
  }
  d.std = std::sqrt(var / static_cast<double>(d.count));
  return d;
}

namespace {

/// The mission's k-th target is the scene's k-th truth entry of that class.
TargetTruth truthOf(const Scene& scene, ClassId class_id, const std::vector<TargetMetrics>& earlier) {
  for (const auto& truth : scene.truth) {
    if (truth.class_id != class_id) continue;
    bool used = false;
    for (const auto& m : earlier) used = used || m.truth.object == truth.object;
    if (!used) return truth;
  }
  return {};
}

/// Ground-truth surface voxels of target bit `bit`'s ROI, and which of them can be seen
/// from the flight volume (seeableVoxels with the depth camera's range and vertical FOV).
void roiSurfaceOf(const GroundTruthVoxels& gt, std::size_t bit, const SightConfig& sight, TargetMetrics* tm) {
  std::vector<Eigen::Vector3i> voxels;
  for (int z = 0; z < gt.dims.z(); ++z)
    for (int y = 0; y < gt.dims.y(); ++y)
      for (int x = 0; x < gt.dims.x(); ++x) {
        const std::size_t i = gt.index(x, y, z);
        if (gt.state[i] == VoxelTruth::kSurface &&
            ((static_cast<unsigned>(gt.roi_bits[i]) >> bit) & 1u) != 0) {
          voxels.emplace_back(x, y, z);
        }
      }
  const std::vector<bool> seeable = seeableVoxels(gt, voxels, sight);
  for (std::size_t n = 0; n < voxels.size(); ++n) {
    const Eigen::Vector3f c = gt.centre(voxels[n].x(), voxels[n].y(), voxels[n].z()).cast<float>();
    tm->roi_surface_W.push_back(c);
    if (seeable[n]) tm->roi_seeable_W.push_back(c);
  }
}

Eigen::AlignedBox3d boxOf(const BoundsConfig& b) {
  return {Eigen::Vector3d(b.min_m[0], b.min_m[1], b.min_m[2]),
          Eigen::Vector3d(b.max_m[0], b.max_m[1], b.max_m[2])};
}

std::string timeseriesHeader(std::size_t targets) {
  std::string h = "t_s,x_m,y_m,z_m,yaw_rad,mode,target_index,observed_voxels,plans,path_directivity";
  for (std::size_t k = 0; k < targets; ++k) {
    const std::string n = std::to_string(k);
    h += ",roi_progress_" + n + ",roi_volume_" + n + ",roi_surface_coverage_" + n + ",roi_to_full_volume_" +
         n + ",roi_to_full_surface_" + n;
  }
  return h + "\n";
}

void writeViews(const std::string& path, const std::vector<ViewRecord>& views) {
  std::ofstream out(path);
  out << "t_s,x_m,y_m,z_m,yaw_rad,mode,target_index,after_detection,directivity,target_voxels,s_unknown,s_"
         "refine,"
         "s_surround\n";
  for (const auto& v : views) {
    out << v.t_s << "," << v.p_W.x() << "," << v.p_W.y() << "," << v.p_W.z() << "," << v.yaw_rad << ","
        << (v.acquisition ? "acquisition" : "search") << "," << v.target << "," << (v.after_detection ? 1 : 0)
        << ",";
    if (std::isfinite(v.directivity)) out << v.directivity;
    out << "," << v.target_voxels << "," << v.terms.unknown << "," << v.terms.refine << ","
        << v.terms.surround << "\n";
  }
}

/// The per-target and directivity keys of the summary from the harness's records.
void summariseTargets(const std::vector<TargetMetrics>& metrics, std::size_t samples, MissionSummary* s) {
  const auto mean = [&](double sum) { return sum / static_cast<double>(std::max<std::size_t>(1, samples)); };
  for (const auto& tm : metrics) {
    s->targets_found += tm.detected_at_s >= 0.0 ? 1 : 0;
    s->time_to_detection_s.push_back(tm.detected_at_s);
    s->time_to_acquisition_s.push_back(tm.acquisition_at_s);
    s->time_to_termination_s.push_back(tm.terminated_at_s);
    s->final_roi_progress.push_back(tm.now.progress);
    s->final_roi_volume.push_back(tm.now.volume);
    s->final_roi_surface_coverage.push_back(tm.now.surface_coverage);
    s->roi_surface_voxels.push_back(static_cast<double>(tm.roi_surface_W.size()));
    s->roi_seeable_voxels.push_back(static_cast<double>(tm.roi_seeable_W.size()));
    s->roi_volume_60s_after_detection.push_back(tm.has_after_detection_60s ? tm.after_detection_60s.volume
                                                                           : -1.0);
    s->roi_surface_coverage_60s_after_detection.push_back(
        tm.has_after_detection_60s ? tm.after_detection_60s.surface_coverage : -1.0);
    s->final_roi_to_full_volume.push_back(tm.now.to_full_volume);
    s->mean_roi_to_full_volume.push_back(mean(tm.sum.to_full_volume));
    s->final_roi_to_full_surface.push_back(tm.now.to_full_surface);
    s->mean_roi_to_full_surface.push_back(mean(tm.sum.to_full_surface));
  }
}

}  // namespace

/// How long after a target's first detection the `*_60s_after_detection` keys sample [s].
constexpr double kAfterDetectionSample_s = 60.0;

Result<MissionSummary, std::string> runMission(const MissionRunOptions& o) {
  auto scene_r = loadScene(scenePath(o.scenes_dir, o.mission.scene));
  if (!scene_r) return Err{std::string(scene_r.error())};
  const Scene& scene = scene_r.value();

  // The onboard side is told the flight volume (the room, less the body and a margin),
  // the planner and the targets; nothing privileged.
  OnboardConfig onboard = o.onboard;
  onboard.planning.bounds = flightBounds(scene, onboard.planning.rrt.vehicle_radius_m);
  applyPlanner(o.mission.planner, &onboard);
  onboard.planning.rrt.seed = o.mission.seed;
  std::vector<ClassId> targets;
  for (const auto& name : o.mission.targets) {
    const auto id = classId(name);
    if (!id) return Err{"unknown target class '" + name + "'"};
    targets.push_back(*id);
  }

  // The planner's deadline and timings in CPU time of the thread that plans (the lockstep
  // loop's): the time that is charged to the flight, whatever else runs on the machine.
  ThreadCpuClock planner_clock;
  auto pipeline_r = OnboardPipeline::create(onboard, targets, planner_clock);
  if (!pipeline_r) return Err{std::string("onboard pipeline: ") + std::string(pipeline_r.error().message())};
  OnboardPipeline& pipeline = *pipeline_r.value();

  SimCameraConfig cc;
  cc.geometry = onboard.perception.camera;
  cc.noise = o.mission.noise;
  cc.seed = static_cast<std::uint64_t>(o.mission.seed);
  auto camera_r = SimCamera::create(scene, cc);
  if (!camera_r) return Err{"camera: " + camera_r.error()};

  VehicleDynamics vehicle(dynamicsFor(onboard), scene.start_p_W, scene.start_yaw_rad);
  const double body_radius_m = onboard.planning.rrt.vehicle_radius_m * 0.5;
  CollisionMonitor collisions(scene, body_radius_m);

  // Ground truth for the ROI metrics, at the map's voxel size; the seeable surface from
  // wherever the body fits in the flight volume, with the depth camera's reach.
  auto gt_r = voxelise(scene, onboard.mapping.voxel_size_m);
  if (!gt_r) return Err{"ground truth: " + gt_r.error()};
  const GroundTruthVoxels& gt = gt_r.value();
  SightConfig sight;
  sight.flight_W = boxOf(onboard.planning.bounds);
  sight.max_range_m = onboard.perception.camera.max_range_m;
  sight.vfov_deg = onboard.perception.camera.depth_vfov_deg;
  sight.clearance_m = body_radius_m;
  std::vector<TargetMetrics> metrics;
  for (std::size_t k = 0; k < o.mission.targets.size(); ++k) {
    TargetMetrics tm;
    tm.truth = truthOf(scene, targets[k], metrics);
    roiSurfaceOf(gt, std::min(k, GroundTruthVoxels::kMaxTargets - 1), sight, &tm);
    metrics.push_back(std::move(tm));
  }

  const bool deterministic = o.mission.compute_time_scale == 0.0;
  ThreadCpuTimer cpu_timer;
  FixedCostTimer no_cost(Duration::zero());
  ComputeTimer& timer =
      deterministic ? static_cast<ComputeTimer&>(no_cost) : static_cast<ComputeTimer&>(cpu_timer);
  LockstepConfig lc;
  lc.camera_rate_hz = 5.0;
  lc.control_rate_hz = 50.0;
  lc.compute_time_scale = o.mission.compute_time_scale;
  lc.duration_s = o.mission.duration_s;
  lc.body_radius_m = body_radius_m;
  ManualClock clock;
  LockstepLoop loop(lc, clock, vehicle, *camera_r.value(), collisions, timer);
  OnboardAdapter adapter(pipeline, onboard, metrics, o.mission.compute_time_scale, planner_clock);
  adapter.recordCollisionsIn(&collisions);
  // Setpoints reach the vehicle the way they do on the real one: DroneCAN + MAVLink over
  // the (emulated) bus to the emulated autopilot, which flies the dynamics.
  CanLinkedVehicleConfig vc;
  vc.link = onboard.link;
  vc.autopilot.airborne_start = true;  // missions start hovering at the scene's start pose
  CanLinkedVehicle linked(vc, clock, vehicle);
  if (const Status opened = linked.open(); !opened.isOk()) {
    return Err{std::string("autopilot link: ") + std::string(opened.message())};
  }
  CanLinkedOnboard through_can(adapter, linked);

  std::ofstream csv;
  if (!o.out_dir.empty()) {
    std::filesystem::create_directories(o.out_dir);
    csv.open(o.out_dir + "/timeseries.csv");
    csv << timeseriesHeader(metrics.size());
  }

  std::vector<double> path_directivity;
  const auto sample = [&](double t) {
    const mapping::SemanticTsdfMap& map = pipeline.map();
    const auto all = map.countStates();
    for (TargetMetrics& tm : metrics) {
      tm.now = roiFigures(map, all, tm);
      accumulate(&tm.sum, tm.now);
      if (tm.detected_at_s < 0.0 && detectedInMap(map, tm.truth)) tm.detected_at_s = t;
      if (tm.detected_at_s >= 0.0 && !tm.has_after_detection_60s &&
          t >= tm.detected_at_s + kAfterDetectionSample_s) {
        tm.after_detection_60s = tm.now;
        tm.has_after_detection_60s = true;
      }
    }
    // The flown camera axis against the pursued target, once that target has been found.
    const VehicleState& s = vehicle.state();
    double d = std::numeric_limits<double>::quiet_NaN();
    if (!metrics.empty()) {
      const TargetMetrics& pursued = metrics[std::min(adapter.pursuedTarget(), metrics.size() - 1)];
      if (pursued.detected_at_s >= 0.0) {
        d = directivity(s.p_W_B, yawOf(s), pursued.truth.p_W);
        path_directivity.push_back(d);
      }
    }
    if (csv.is_open()) {
      csv << t << "," << s.p_W_B.x() << "," << s.p_W_B.y() << "," << s.p_W_B.z() << "," << yawOf(s) << ","
          << modeName(adapter.mode_) << "," << adapter.target_index_ << "," << all.observed() << ","
          << adapter.plan_times_s_.size() << ",";
      if (std::isfinite(d)) csv << d;
      for (const auto& tm : metrics) {
        csv << "," << tm.now.progress << "," << tm.now.volume << "," << tm.now.surface_coverage << ","
            << tm.now.to_full_volume << "," << tm.now.to_full_surface;
      }
      csv << "\n";
    }
  };

  std::size_t samples = 0;
  double next_progress = o.progress_every_s;
  double acquisition_since_s = -1.0;
  while (toSeconds(clock.now()) < o.mission.duration_s && !adapter.done_) {
    loop.runFor(through_can, std::chrono::seconds(1));
    const double t = toSeconds(clock.now());
    sample(t);
    if (acquisition_since_s < 0.0 && adapter.mode_ == planning::Mode::kAcquisition) acquisition_since_s = t;
    if (o.stop_after_acquisition_s >= 0.0 && acquisition_since_s >= 0.0 &&
        t - acquisition_since_s >= o.stop_after_acquisition_s) {
      break;
    }
    ++samples;
    if (o.progress && o.progress_every_s > 0.0 && t >= next_progress) {
      next_progress += o.progress_every_s;
      char line[256];
      std::snprintf(
          line, sizeof line, "t %6.1f s  mode %-11s target %zu/%zu  roi %.2f  plans %zu", t,
          modeName(adapter.mode_), std::min(adapter.target_index_ + 1, metrics.size()), metrics.size(),
          metrics.empty() ? 0.0 : metrics[std::min(adapter.target_index_, metrics.size() - 1)].now.progress,
          adapter.plan_times_s_.size());
      o.progress(line);
    }
  }
  sample(toSeconds(clock.now()));
  if (o.at_end) o.at_end(pipeline.map(), adapter.state_);
  ++samples;
  // The planner ended the mission itself: its map is final, so is the 60 s sample.
  for (TargetMetrics& tm : metrics) {
    if (adapter.done_ && tm.detected_at_s >= 0.0 && !tm.has_after_detection_60s) {
      tm.after_detection_60s = tm.now;
      tm.has_after_detection_60s = true;
    }
  }

  MissionSummary s;
  s.mission = o.mission.name;
  s.planner = toString(o.mission.planner);
  s.seed = o.mission.seed;
  s.sim_time_s = toSeconds(clock.now());
  s.completed = adapter.done_;
  s.targets = metrics.size();
  summariseTargets(metrics, samples, &s);
  std::vector<double> all_views, after_detection;
  for (const auto& v : adapter.views_) {
    s.views_acquisition += v.acquisition ? 1u : 0u;
    all_views.push_back(v.directivity);
    if (v.after_detection) after_detection.push_back(v.directivity);
  }
  s.views = adapter.views_.size();
  s.directivity = directivityStats(all_views);
  s.directivity_from_detection = directivityStats(after_detection);
  s.path_directivity = directivityStats(path_directivity);
  s.path_length_m = adapter.path_m_;
  s.plans = adapter.plan_times_s_.size();
  s.planning_median_s = quantile(adapter.plan_times_s_, 0.5);
  s.planning_p95_s = quantile(adapter.plan_times_s_, 0.95);
  s.collisions = collisions.eventCount();
  s.collision_events = collisionRecords(scene, collisions);
  s.link.transport = linked.transportName();
  s.link.autopilot = onboard.link.autopilot == AutopilotKind::kPx4 ? "px4" : "ardupilot";
  s.link.setpoints_sent = linked.linkStats().setpoints_sent;
  s.link.keepalive_setpoints_sent = linked.linkStats().keepalive_setpoints_sent;
  s.link.link_losses = linked.linkStats().link_losses;
  s.link.control_losses = linked.linkStats().control_losses;
  s.link.autopilot_failsafes = linked.autopilot().stats().failsafes;
  s.link.autopilot_setpoints_accepted = linked.autopilot().stats().setpoints_accepted;
  s.link.in_control_at_end = linked.link().autopilotInControlMode();
  s.limits_exceeded = vehicle.limits().exceeded();
  s.max_speed_mps = vehicle.limits().max_speed_mps;
  s.max_acceleration_mps2 = vehicle.limits().max_acceleration_mps2;
  s.max_acceleration_at_s = toSeconds(vehicle.limits().max_acceleration_at);
  if (vehicle.limits().exceeded()) s.first_limit_exceeded_s = toSeconds(vehicle.limits().first_exceeded);
  s.acceleration_exceeded_runs = vehicle.limits().acceleration_exceeded_runs;
  s.max_yaw_rate_radps = vehicle.limits().max_yaw_rate_radps;

  if (!o.out_dir.empty()) {
    std::ofstream(o.out_dir + "/summary.json") << toJson(s) << "\n";
    const mapping::Mesh mesh = mapping::extractMesh(pipeline.map());
    (void)mapping::writePly(mesh, (o.out_dir + "/mesh.ply").c_str());
    writeViews(o.out_dir + "/views.csv", adapter.views_);
    std::vector<TargetTruth> truths;
    for (const auto& tm : metrics) truths.push_back(tm.truth);
    std::ofstream(o.out_dir + "/scene.json") << sceneJson(scene, truths, onboard.perception.camera) << "\n";
  }
  return s;
}

std::vector<CollisionRecord> collisionRecords(const Scene& scene, const CollisionMonitor& monitor) {
  std::vector<CollisionRecord> out;
  const auto arr = [](const Eigen::Vector3d& v) { return std::array<double, 3>{v.x(), v.y(), v.z()}; };
  for (std::size_t i = 0; i < monitor.storedEvents(); ++i) {
    const CollisionEvent& e = monitor.events()[i];
    CollisionRecord r;
    r.t_s = toSeconds(e.stamp - TimePoint{});
    r.p_W = arr(e.p_W);
    r.v_W = arr(e.v_W);
    r.speed_mps = e.v_W.norm();
    r.object = scene.objects[e.object].name;
    r.object_class = std::string(className(scene.objects[e.object].class_id));
    r.part = e.part;
    r.penetration_m = e.penetration_m;
    r.plan = e.plan;
    r.plan_t_s = e.plan_t_s;
    r.segment = e.segment;
    r.segment_from_W = arr(e.segment_from_W);
    r.segment_to_W = arr(e.segment_to_W);
    out.push_back(std::move(r));
  }
  return out;
}

DynamicsConfig dynamicsFor(const OnboardConfig& onboard) noexcept {
  DynamicsConfig dc;
  dc.limits.max_velocity_mps = onboard.planning.limits.max_velocity_mps;
  dc.limits.max_acceleration_mps2 = onboard.planning.limits.max_acceleration_mps2;
  dc.limits.max_yaw_rate_radps = onboard.planning.limits.max_yaw_rate_radps;
  return dc;
}

// nlohmann/json writes the keys in this order, escapes the strings and writes NaN as null.
std::string toJson(const MissionSummary& s) {
  nlohmann::ordered_json j;
  j["mission"] = s.mission;
  j["planner"] = s.planner;
  j["seed"] = s.seed;
  j["sim_time_s"] = s.sim_time_s;
  j["completed"] = s.completed;
  j["targets"] = s.targets;
  j["targets_found"] = s.targets_found;
  j["time_to_detection_s"] = s.time_to_detection_s;
  j["time_to_acquisition_s"] = s.time_to_acquisition_s;
  j["time_to_termination_s"] = s.time_to_termination_s;
  j["final_roi_progress"] = s.final_roi_progress;
  j["final_roi_volume"] = s.final_roi_volume;
  j["final_roi_surface_coverage"] = s.final_roi_surface_coverage;
  j["roi_surface_voxels"] = s.roi_surface_voxels;
  j["roi_seeable_voxels"] = s.roi_seeable_voxels;
  j["roi_volume_60s_after_detection"] = s.roi_volume_60s_after_detection;
  j["roi_surface_coverage_60s_after_detection"] = s.roi_surface_coverage_60s_after_detection;
  j["final_roi_to_full_volume"] = s.final_roi_to_full_volume;
  j["mean_roi_to_full_volume"] = s.mean_roi_to_full_volume;
  j["final_roi_to_full_surface"] = s.final_roi_to_full_surface;
  j["mean_roi_to_full_surface"] = s.mean_roi_to_full_surface;
  const auto stats = [&](const std::string& prefix, const DirectivityStats& d) {
    j[prefix + "_mean"] = d.mean;
    j[prefix + "_std"] = d.std;
    j[prefix + "_histogram"] = d.histogram;
    j[prefix + "_count"] = d.count;
  };
  stats("directivity", s.directivity);
  stats("directivity_from_detection", s.directivity_from_detection);
  stats("path_directivity", s.path_directivity);
  j["views"] = s.views;
  j["views_acquisition"] = s.views_acquisition;
  j["path_length_m"] = s.path_length_m;
  j["plans"] = s.plans;
  j["planning_median_s"] = s.planning_median_s;
  j["planning_p95_s"] = s.planning_p95_s;
  j["collisions"] = s.collisions;
  j["collision_events"] = collisionJson(s.collision_events);
  j["limits_exceeded"] = s.limits_exceeded;
  j["max_speed_mps"] = s.max_speed_mps;
  j["max_acceleration_mps2"] = s.max_acceleration_mps2;
  j["max_acceleration_at_s"] = s.max_acceleration_at_s;
  j["first_limit_exceeded_s"] = s.first_limit_exceeded_s;
  j["acceleration_exceeded_runs"] = s.acceleration_exceeded_runs;
  j["max_yaw_rate_radps"] = s.max_yaw_rate_radps;
  return j.dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace);
}

std::optional<SummaryFields> readSummaryJson(std::string_view text) {
  const nlohmann::json j =
      nlohmann::json::parse(text.begin(), text.end(), nullptr, /*allow_exceptions=*/false);
  if (!j.is_object()) return std::nullopt;
  const auto number = [](const nlohmann::json& v, std::vector<double>* out) {
    if (v.is_number()) out->push_back(v.get<double>());
    if (v.is_boolean()) out->push_back(v.get<bool>() ? 1.0 : 0.0);
    if (v.is_null()) out->push_back(std::numeric_limits<double>::quiet_NaN());  // NaN was written as null
  };
  SummaryFields out;
  for (const auto& [key, v] : j.items()) {
    SummaryValue& field = out[key];
    if (v.is_string()) {
      field.text = v.get<std::string>();
    } else if (v.is_array()) {
      for (const auto& e : v) number(e, &field.numbers);  // objects (collision_events) are left out
    } else {
      number(v, &field.numbers);
    }
  }
  return out;
}

}  // namespace snbv::sim
