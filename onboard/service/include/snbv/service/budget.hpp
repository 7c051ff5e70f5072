#pragma once
/// What a configuration costs before anything is allocated: the memory every part sized
/// from config takes, and the checks that make "--check says valid" mean "it runs":
/// memory below the ceiling (service.memory_max_mib, the unit's MemoryMax), control and
/// setpoint rates that the autopilot accepts, a state directory that is there or can be
/// made. The checks are rules of the onboard file's schema (onboardSchema(), onboard/app:
/// run at load, exit 2 with file and key; checkOnboardConfig() runs them again on a
/// configuration changed after loading). Start-up only.

#include <functional>
#include <string>
#include <type_traits>
#include <vector>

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

[[nodiscard]] MemoryBudget memoryBudget(const OnboardServiceConfig& config) noexcept;

/// Empty when `dir` is a writable directory, or missing with a writable nearest existing
/// ancestor (the service makes it at start); else the problem, naming the path.
[[nodiscard]] std::string stateDirProblem(const std::string& dir);

/// One budget rule: the key it points at, what is allowed, the test ("" when valid).
struct BudgetRule {
  std::string key;
  std::string rule;
  std::function<std::string(const OnboardServiceConfig&)> test;
};
[[nodiscard]] const std::vector<BudgetRule>& budgetRules();

/// Adds the budget rules to a root schema whose struct holds an OnboardServiceConfig.
template <typename T>
requires std::is_base_of_v<OnboardServiceConfig, T>
void addBudgetChecks(config::TypedSection<T>& schema) {
  for (const BudgetRule& r : budgetRules()) {
    schema.addCheck(r.key, r.rule, [test = r.test](const T& c) { return test(c); });
  }
}

}  // namespace snbv
