#pragma once
/// Loading the onboard configuration from its files, in one place for the service and the
/// SIL: the planner file (config/planner/<kind>.yaml: every planner constant, the
/// planning section at its root) first, then the onboard file (config/onboard.yaml or
/// sil_onboard.yaml), whose optional `planning:` keys override the planner file's for
/// this vehicle. Keys absent from both keep the defaults in code. Start-up only.

#include <string>

#include "snbv/common/status.hpp"
#include "snbv/config/loader.hpp"
#include "snbv/service/onboard_config.hpp"

namespace snbv {

/// `planner_path` empty: the onboard file alone. Errors name the file, line and key.
[[nodiscard]] Result<OnboardConfig, config::ConfigError> loadOnboardConfig(const std::string& onboard_path,
                                                                           const std::string& planner_path);

}  // namespace snbv
