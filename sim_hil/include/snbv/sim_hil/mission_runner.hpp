#pragma once
/// A whole SIL mission in lockstep: the scene, the simulated camera and vehicle, and the
/// onboard pipeline (the code that flies: perception, mapping, planner, trajectory),
/// measured the way the paper does (§4.2): ROI reconstruction progress and ROI-to-full
/// ratio over time, perspective directivity of every selected view (eqs. 8–9), time to
/// first detection of each target, path length, planning time, collisions and limit
/// violations. Results: DIR/timeseries.csv and DIR/summary.json (keys in the README),
/// DIR/mesh.ply.

#include <cstdint>
#include <functional>
#include <string>

#include "snbv/mapping/map.hpp"
#include "snbv/msgs/vehicle.hpp"
#include "snbv/service/onboard_config.hpp"
#include "snbv/sim_hil/mission_config.hpp"
#include "snbv/sim_hil/scene.hpp"

namespace snbv::sim {

struct MissionSummary {
  std::string mission;
  std::string planner;
  std::int64_t seed = 0;
  double sim_time_s = 0.0;
  bool completed = false;           ///< the planner reported every target acquired (or exploration done)
  std::size_t targets = 0;
  std::size_t targets_found = 0;
  std::vector<double> time_to_detection_s;   ///< per target, −1 if never
  std::vector<double> time_to_termination_s; ///< per target (S-NBV), −1 if never
  std::vector<double> final_roi_progress;    ///< per target, fraction of ROI surface observed OCCUPIED
  std::vector<double> final_roi_to_full;     ///< per target
  double directivity_mean = 0.0;
  double directivity_std = 0.0;
  std::array<std::size_t, 4> directivity_histogram{};  ///< [−1,−0.5), [−0.5,0), [0,0.5), [0.5,1]
  std::size_t views = 0;
  double path_length_m = 0.0;
  double planning_median_s = 0.0;
  double planning_p95_s = 0.0;
  std::size_t plans = 0;
  std::size_t collisions = 0;
  bool limits_exceeded = false;
  double max_speed_mps = 0.0;
  double max_acceleration_mps2 = 0.0;
  double max_yaw_rate_radps = 0.0;
};

struct MissionRunOptions {
  MissionConfig mission;
  OnboardConfig onboard;
  std::string scenes_dir;   ///< where <scene>.yaml lives
  std::string out_dir;      ///< results; created if missing; empty: no files
  double progress_every_s = 10.0;  ///< progress line period (sim time); 0: none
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

/// summary as one flat JSON object.
[[nodiscard]] std::string toJson(const MissionSummary& summary);

}  // namespace snbv::sim
