#pragma once
/// What a configuration costs before anything is allocated: the memory every part sized
/// from config takes, and the checks that make "--check says valid" mean "it runs":
/// memory below the ceiling (service.memory_max_mib, the unit's MemoryMax), control and
/// setpoint rates that the autopilot accepts, a state directory that is there or can be
/// made. The checks are rules of onboardSchema() (run at load, exit 2 with file and key);
/// checkOnboardConfig() runs them again on a configuration changed after loading (the SIL
/// sets the flight volume from its scene). Start-up only.

#include <string>

#include "snbv/config/loader.hpp"
#include "snbv/service/onboard_config.hpp"

namespace snbv {

/// Bytes per depth pixel of the perception and pipeline images outside the frame slots
/// (the segmenter's 74 B of images and lists, OpenCV's labelling scratch, the label
/// frame, predicted instances): an upper estimate from the arrays sized per pixel.
inline constexpr double kPerceptionBytesPerDepthPixel = 96.0;
/// Room kept under the ceiling for what config does not size: code, thread stacks, DDS,
/// OMPL's tree, the log queue, the allocator's own overhead.
inline constexpr double kUnsizedHeadroomBytes = 128.0 * 1024.0 * 1024.0;
/// ArduPilot's GUID_TIMEOUT: a velocity target older than this is dropped (CAN.md).
inline constexpr double kAutopilotVelocityTimeout_s = 3.0;

struct MemoryBudget {
  double map_pool_bytes = 0.0;       ///< mapping.pool_blocks × block bytes (both layers)
  double planning_grid_bytes = 0.0;  ///< grids over planning.bounds (NbvPlanner::gridBytes)
  double frame_bytes = 0.0;          ///< frame slots + per-pixel perception images
  double mesh_bytes = 0.0;           ///< the mesh's copy of the map (service.mesh_max_blocks)
  double total_bytes = 0.0;          ///< the above + kUnsizedHeadroomBytes
  double ceiling_bytes = 0.0;        ///< service.memory_max_mib
};

[[nodiscard]] MemoryBudget memoryBudget(const OnboardConfig& config) noexcept;

/// Runs every rule of onboardSchema() on `config`; the first broken one as the loader
/// reports it, with `source` as the file name.
[[nodiscard]] Result<config::Loaded, config::ConfigError> checkOnboardConfig(const OnboardConfig& config,
                                                                             const std::string& source);

/// Empty when `dir` is a writable directory, or missing with a writable nearest existing
/// ancestor (the service makes it at start); else the problem, naming the path.
[[nodiscard]] std::string stateDirProblem(const std::string& dir);

/// Adds the budget rules above to the root schema (called by onboardSchema()).
void addBudgetChecks(config::TypedSection<OnboardConfig>& schema);

}  // namespace snbv
