#pragma once
/// A SIL mission (config/missions/*.yaml): which scene, which targets in which order,
/// which planner, for how long, with which noise and seed.

#include <cstdint>
#include <string>
#include <vector>

namespace snbv::sim {

/// The planner a mission flies; kSnbvRandomYaw is the ablation: S-NBV with its per-view
/// yaw choice off (planning.yaw.choose = false).
enum class PlannerKind { kSnbv, kSnbvRandomYaw, kRhNbv, kFrontier };
enum class DepthNoise { kNone, kRealSense };
enum class SegmentationNoise { kClean, kRealistic };

struct NoiseConfig {
  DepthNoise depth = DepthNoise::kRealSense;
  SegmentationNoise segmentation = SegmentationNoise::kClean;
};

struct MissionConfig {
  std::string name = "mission";
  std::string scene = "collapsed_room";        ///< config/scenes/<scene>.yaml
  std::vector<std::string> targets{"person"};  ///< COCO classes, acquired in this order
  PlannerKind planner = PlannerKind::kSnbv;
  double duration_s = 300.0;        ///< simulated time limit
  std::int64_t seed = 1;            ///< all randomness derives from it
  double compute_time_scale = 1.0;  ///< planner compute time charged to sim time
  NoiseConfig noise;
  std::string onboard_config = "../onboard.yaml";  ///< relative to the mission file
};

/// The mission file's name of `kind` (snbv, snbv_random_yaw, rhnbv, frontier).
[[nodiscard]] const char* toString(PlannerKind kind) noexcept;
/// The planner file it flies with, config/planner/<name>.yaml: the ablation flies S-NBV's.
[[nodiscard]] const char* plannerFileName(PlannerKind kind) noexcept;

}  // namespace snbv::sim
