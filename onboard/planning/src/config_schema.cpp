#include "snbv/planning/config_schema.hpp"

// The keys are declared in snbv/planning/config.hpp (one table per section); here each
// section gets its name, its meaning and the rules across its keys.

namespace snbv {

namespace {

const config::TypedSection<RrtConfig>& rrtSchema() {
  static const auto schema = [] {
    config::TypedSection<RrtConfig> s("rrt", "RRT* candidate tree in observed free space");
    SNBV_CONFIG_ENTRIES(s, SNBV_RRT_KEYS);
    return s;
  }();
  return schema;
}

const config::TypedSection<BoundsConfig>& boundsSchema() {
  static const auto schema = [] {
    config::TypedSection<BoundsConfig> s("bounds", "Flight volume the planner may use (W, ENU)");
    SNBV_CONFIG_ENTRIES(s, SNBV_BOUNDS_KEYS);
    s.addCheck("max_m", "max_m above min_m on every axis", [](const BoundsConfig& b) {
      for (int i = 0; i < 3; ++i) {
        if (!(b.max_m[static_cast<std::size_t>(i)] > b.min_m[static_cast<std::size_t>(i)])) return std::string("empty flight volume");
      }
      return std::string();
    });
    return s;
  }();
  return schema;
}

const config::TypedSection<GainConfig>& gainSchema() {
  static const auto schema = [] {
    config::TypedSection<GainConfig> s("gain", "Visibility and semantic gains (paper eqs. 1-7)");
    SNBV_CONFIG_ENTRIES(s, SNBV_GAIN_KEYS);
    return s;
  }();
  return schema;
}

const config::TypedSection<YawConfig>& yawSchema() {
  static const auto schema = [] {
    config::TypedSection<YawConfig> s("yaw", "Heading of each candidate view");
    SNBV_CONFIG_ENTRIES(s, SNBV_YAW_KEYS);
    return s;
  }();
  return schema;
}

const config::TypedSection<TerminationConfig>& terminationSchema() {
  static const auto schema = [] {
    config::TypedSection<TerminationConfig> s("termination", "Acquisition termination (Algorithm 1)");
    SNBV_CONFIG_ENTRIES(s, SNBV_TERMINATION_KEYS);
    return s;
  }();
  return schema;
}

const config::TypedSection<LimitsConfig>& limitsSchema() {
  static const auto schema = [] {
    config::TypedSection<LimitsConfig> s("limits", "Vehicle limits (paper, Table 1)");
    SNBV_CONFIG_ENTRIES(s, SNBV_LIMITS_KEYS);
    return s;
  }();
  return schema;
}

const config::TypedSection<RhNbvConfig>& rhnbvSchema() {
  static const auto schema = [] {
    config::TypedSection<RhNbvConfig> s("rhnbv", "RH-NBV baseline (Bircher et al. 2016)");
    SNBV_CONFIG_ENTRIES(s, SNBV_RHNBV_KEYS);
    return s;
  }();
  return schema;
}

const config::TypedSection<FrontierConfig>& frontierSchema() {
  static const auto schema = [] {
    config::TypedSection<FrontierConfig> s("frontier", "Frontier baseline (Yoder & Scherer 2016)");
    SNBV_CONFIG_ENTRIES(s, SNBV_FRONTIER_KEYS);
    return s;
  }();
  return schema;
}

}  // namespace

const config::TypedSection<PlanningConfig>& planningSchema() {
  static const auto schema = [] {
    config::TypedSection<PlanningConfig> s("planning", "Semantic-aware NBV planner");
    SNBV_CONFIG_ENTRIES(s, SNBV_PLANNING_KEYS);
    return s;
  }();
  return schema;
}

}  // namespace snbv
