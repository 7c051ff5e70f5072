#pragma once
/// A whole SIL mission in lockstep: the scene, the simulated camera and vehicle, and the
/// onboard pipeline (the code that flies: perception, mapping, planner, trajectory),
/// measured the way the paper does (§4.2): ROI reconstruction progress, normalised ROI
/// volume, ROI surface coverage and ROI-to-full ratios (volume and surfaces) over time,
/// perspective directivity of every selected view and along the flown path (eqs. 8–9), time to
/// first detection of each target, path length, planning time, collisions and limit
/// violations. Results: DIR/timeseries.csv and DIR/summary.json (keys in the README),
/// DIR/mesh.ply, and for the plots DIR/views.csv (every selected view) and DIR/scene.json
/// (the floor plan, privileged: plots only).

#include <array>
#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "snbv/mapping/map.hpp"
#include "snbv/msgs/vehicle.hpp"
#include "snbv/onboard_config/onboard_config.hpp"
#include "snbv/sim_hil/mission_config.hpp"
#include "snbv/sim_hil/scene.hpp"
#include "snbv/sim_hil/vehicle_dynamics.hpp"

namespace snbv::sim {

/// Eq. 9 over a set of views or samples: the cosine between the level camera axis and the
/// direction to the target, its mean, population std, histogram and count.
struct DirectivityStats {
  double mean = 0.0;                       ///< [−1, 1]; 0 when count is 0
  double std = 0.0;                        ///< population std [0, 1]
  std::array<std::size_t, 4> histogram{};  ///< [−1,−0.5), [−0.5,0), [0,0.5), [0.5,1]
  std::size_t count = 0;                   ///< values (NaNs, views on the target itself, left out)
};

/// How the mission's setpoints went through the autopilot link (not in summary.json).
struct MissionLinkSummary {
  std::string transport;  ///< "dronecan" or "udp"
  std::string autopilot;  ///< "ardupilot" or "px4"
  std::uint64_t setpoints_sent = 0;
  std::uint64_t keepalive_setpoints_sent = 0;  ///< PX4: holds streamed before OFFBOARD / without a goal
  std::uint64_t link_losses = 0;
  std::uint64_t control_losses = 0;
  std::uint64_t autopilot_failsafes = 0;
  std::uint64_t autopilot_setpoints_accepted = 0;
  bool in_control_at_end = false;  ///< the autopilot reported itself armed in GUIDED / OFFBOARD
};

/// One collision as summary.json "collision_events" has it (CollisionEvent with names).
struct CollisionRecord {
  double t_s = 0.0;             ///< simulated time of the first contact sample [s]
  std::array<double, 3> p_W{};  ///< body position [m]
  std::array<double, 3> v_W{};  ///< body velocity [m/s]
  double speed_mps = 0.0;
  std::string object;                      ///< scene object hit (e.g. "wall_west", "chair_2")
  std::string object_class;                ///< its COCO class
  int part = -1;                           ///< its part (scene file's parts list); −1: a mesh
  double penetration_m = 0.0;              ///< body radius − distance at first contact
  std::int64_t plan = -1;                  ///< 0-based plan being flown; −1 before the first
  double plan_t_s = 0.0;                   ///< time into that plan's trajectory [s]
  int segment = -1;                        ///< trajectory segment nearest the contact; −1: a hold
  std::array<double, 3> segment_from_W{};  ///< the segment's viewpoints [m]
  std::array<double, 3> segment_to_W{};
};

struct MissionSummary {
  std::string mission;
  std::string planner;
  std::int64_t seed = 0;
  MissionLinkSummary link;
  double sim_time_s = 0.0;
  bool completed = false;  ///< the planner reported every target acquired (or exploration done)
  std::size_t targets = 0;
  std::size_t targets_found = 0;
  std::vector<double> time_to_detection_s;    ///< per target, −1 if never
  std::vector<double> time_to_acquisition_s;  ///< per target: S-NBV's first acquisition plan, −1 if never
  std::vector<double> time_to_termination_s;  ///< per target (S-NBV), −1 if never
  std::vector<double> final_roi_progress;     ///< per target, fraction of ROI surface observed OCCUPIED
  std::vector<double>
      final_roi_volume;  ///< per target, observed (FREE or OCCUPIED) share of the ROI's voxels
  std::vector<double>
      final_roi_surface_coverage;          ///< per target, OCCUPIED share of the ROI's seeable surface voxels
  std::vector<double> roi_surface_voxels;  ///< per target, ground-truth surface voxels in the ROI
  std::vector<double> roi_seeable_voxels;  ///< per target, of those, seeable from the flight volume
  /// Per target, normalised ROI volume and surface coverage 60 s after the target's first
  /// detection (the final values if the planner ended the mission earlier); −1 if never.
  std::vector<double> roi_volume_60s_after_detection;
  std::vector<double> roi_surface_coverage_60s_after_detection;
  std::vector<double> final_roi_to_full_volume;   ///< per target, observed voxels in ROI / in the map
  std::vector<double> mean_roi_to_full_volume;    ///< per target, mean of the 1 Hz samples over the mission
  std::vector<double> final_roi_to_full_surface;  ///< per target, OCCUPIED voxels in ROI / in the map
  std::vector<double> mean_roi_to_full_surface;   ///< per target, mean of the 1 Hz samples
  DirectivityStats directivity;                   ///< every selected view
  DirectivityStats directivity_from_detection;  ///< views selected after the pursued target's first detection
  DirectivityStats path_directivity;            ///< flown camera axis at 1 Hz, after that detection
  std::size_t views = 0;                        ///< selected views (plans that flew somewhere)
  std::size_t views_acquisition = 0;            ///< of those, chosen with K = 0 (acquisition)
  double path_length_m = 0.0;
  double planning_median_s = 0.0;
  double planning_p95_s = 0.0;
  std::size_t plans = 0;
  std::size_t collisions = 0;
  std::vector<CollisionRecord> collision_events;  ///< the first CollisionMonitor::kMaxEvents of them
  bool limits_exceeded = false;
  double max_speed_mps = 0.0;
  double max_acceleration_mps2 = 0.0;
  double max_acceleration_at_s = 0.0;            ///< simulated time of max_acceleration_mps2
  double first_limit_exceeded_s = -1.0;          ///< simulated time a limit was first exceeded; < 0: never
  std::uint64_t acceleration_exceeded_runs = 0;  ///< separate stretches above the acceleration limit
  double max_yaw_rate_radps = 0.0;
};

struct MissionRunOptions {
  MissionConfig mission;
  OnboardConfig onboard;
  std::string scenes_dir;                            ///< where <scene>.yaml lives
  std::string out_dir;                               ///< results; created if missing; empty: no files
  double progress_every_s = 10.0;                    ///< progress line period (sim time); 0: none
  std::function<void(const std::string&)> progress;  ///< where progress lines go
  /// Called once at the end with the onboard map and the last vehicle state the onboard
  /// side saw (e.g. to record a mid-mission map for the planning benchmark).
  std::function<void(const mapping::SemanticTsdfMap&, const VehicleState&)> at_end;
  /// ≥ 0: end the mission this long [s, simulated] after S-NBV first enters acquisition
  /// (mid-mission maps for the planning benchmark); −1: run to the mission's end.
  double stop_after_acquisition_s = -1.0;
};

/// Runs the mission to its end (all targets acquired, exploration done, or duration).
/// Error message on a scene, camera or pipeline set-up failure.
[[nodiscard]] Result<MissionSummary, std::string> runMission(const MissionRunOptions& options);

/// The flight volume the onboard side is told for a scene: the room less the body radius
/// and a margin, and at least 0.5 m above the floor.
[[nodiscard]] BoundsConfig flightBounds(const Scene& scene, double vehicle_radius_m);

/// The SIL vehicle for `onboard`: default dynamics, its flown state checked against the
/// planner's limits (planning.limits: speed, acceleration, yaw rate). Pure.
[[nodiscard]] DynamicsConfig dynamicsFor(const OnboardConfig& onboard) noexcept;

/// What flying `planner` means for the onboard configuration: its planning kind, and for
/// the ablation snbv_random_yaw S-NBV with planning.yaw.choose off (the uniformly random
/// yaw of each tree node). Pure; start-up only.
void applyPlanner(PlannerKind planner, OnboardConfig* onboard) noexcept;

/// Eq. 9 for a level camera at p_W with heading yaw_rad [rad, world] against target_W:
/// cos of the angle between the optical axis and the direction to the target; NaN when
/// p_W is on the target. Pure.
[[nodiscard]] double directivity(const Eigen::Vector3d& p_W, double yaw_rad,
                                 const Eigen::Vector3d& target_W) noexcept;

/// Statistics of `values` (NaNs left out). Pure.
[[nodiscard]] DirectivityStats directivityStats(const std::vector<double>& values);

/// summary as one JSON object (summary.json; keys in the README), indented, strings escaped,
/// NaN written as null.
[[nodiscard]] std::string toJson(const MissionSummary& summary);

/// One member of summary.json as the comparison reads it: a number, a boolean (0/1), null
/// (NaN) or an array of those in `numbers`; a string in `text`. Objects inside arrays
/// (collision_events) are left out.
struct SummaryValue {
  std::vector<double> numbers;
  std::string text;
};
using SummaryFields = std::map<std::string, SummaryValue, std::less<>>;

/// Reads a summary.json text; std::nullopt when it is not one JSON object. Allocates.
[[nodiscard]] std::optional<SummaryFields> readSummaryJson(std::string_view text);

class CollisionMonitor;
/// The monitor's stored events with the scene's object names (MissionSummary::collision_events).
[[nodiscard]] std::vector<CollisionRecord> collisionRecords(const Scene& scene,
                                                            const CollisionMonitor& monitor);

}  // namespace snbv::sim
