#include "snbv/planning/config_schema.hpp"

// The keys are declared in snbv/planning/config.hpp (one table per section); here each
// section gets its name, its meaning and the rules across its keys.

namespace snbv {

namespace {

SNBV_CONFIG_SCHEMA(rrtSchema, RrtConfig, SNBV_RRT_KEYS, "rrt", "RRT* candidate tree in observed free space")

const config::TypedSection<BoundsConfig>& boundsSchema() {
  static const auto schema = [] {
    config::TypedSection<BoundsConfig> s("bounds", "Flight volume the planner may use (W, ENU)");
    SNBV_CONFIG_ENTRIES(s, SNBV_BOUNDS_KEYS);
    s.addCheck("max_m", "max_m above min_m on every axis", [](const BoundsConfig& b) {
      for (int i = 0; i < 3; ++i) {
        if (!(b.max_m[static_cast<std::size_t>(i)] > b.min_m[static_cast<std::size_t>(i)]))
          return std::string("empty flight volume");
      }
      return std::string();
    });
    return s;
  }();
  return schema;
}

SNBV_CONFIG_SCHEMA(gainSchema, GainConfig, SNBV_GAIN_KEYS, "gain",
                   "Visibility and semantic gains (paper eqs. 1-7)")

SNBV_CONFIG_SCHEMA(yawSchema, YawConfig, SNBV_YAW_KEYS, "yaw", "Heading of each candidate view")

SNBV_CONFIG_SCHEMA(terminationSchema, TerminationConfig, SNBV_TERMINATION_KEYS, "termination",
                   "Acquisition termination (Algorithm 1)")

SNBV_CONFIG_SCHEMA(limitsSchema, LimitsConfig, SNBV_LIMITS_KEYS, "limits", "Vehicle limits (paper, Table 1)")

SNBV_CONFIG_SCHEMA(rhnbvSchema, RhNbvConfig, SNBV_RHNBV_KEYS, "rhnbv",
                   "RH-NBV baseline (Bircher et al. 2016)")

SNBV_CONFIG_SCHEMA(frontierSchema, FrontierConfig, SNBV_FRONTIER_KEYS, "frontier",
                   "Frontier baseline (Yoder & Scherer 2016)")

}  // namespace

SNBV_CONFIG_SCHEMA(planningSchema, PlanningConfig, SNBV_PLANNING_KEYS, "planning",
                   "Semantic-aware NBV planner")

}  // namespace snbv
