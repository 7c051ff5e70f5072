#pragma once
/// The whole onboard configuration, one section per module as in config/onboard.yaml: what
/// the service runs (OnboardServiceConfig, onboard/service) and the DDS edge's settings
/// (camera frames in, telemetry out). Gathered here, in onboard/app, so that the service
/// library knows nothing of DDS; snbv_onboard and the SIL's processes load it.
///
/// Loading from files, in one place for the service and the SIL: the planner file
/// (config/planner/<kind>.yaml: the planning section at its root, the overrides of the
/// planner's defaults) first, then the onboard file (config/onboard.yaml or
/// sil_onboard.yaml), whose optional `planning:` keys override the planner file's for this
/// vehicle. Keys absent from both keep the defaults in code. Start-up only.

#include <string>

#include "snbv/common/status.hpp"
#include "snbv/config/loader.hpp"
#include "snbv/dds/config.hpp"
#include "snbv/service/onboard_config.hpp"

namespace snbv {

struct OnboardConfig : OnboardServiceConfig {
  dds::DdsConfig dds;  ///< camera frames in, telemetry out (Cyclone DDS, ROS 2 wire types)
};

/// Root schema of config/onboard.yaml: every module's section, the rules across them
/// (DDS frames carry no pose; the budget rules of service/budget.hpp).
[[nodiscard]] const config::TypedSection<OnboardConfig>& onboardSchema();

/// `planner_path` empty: the onboard file alone. Errors name the file, line and key.
[[nodiscard]] Result<OnboardConfig, config::ConfigError> loadOnboardConfig(const std::string& onboard_path,
                                                                           const std::string& planner_path);

/// Runs every rule of onboardSchema() on `config`; the first broken one as the loader
/// reports it, with `source` as the file name (a configuration changed after loading: the
/// SIL sets the flight volume from its scene; the built-in defaults).
[[nodiscard]] Result<config::Loaded, config::ConfigError> checkOnboardConfig(const OnboardConfig& config,
                                                                             const std::string& source);

}  // namespace snbv
