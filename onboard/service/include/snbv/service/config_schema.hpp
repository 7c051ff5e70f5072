#pragma once
#include "snbv/config/schema.hpp"
#include "snbv/service/config.hpp"

namespace snbv {
[[nodiscard]] const config::TypedSection<ServiceConfig>& serviceSchema();
}  // namespace snbv

#include "snbv/service/onboard_config.hpp"

namespace snbv {
/// Root schema of config/onboard.yaml.
[[nodiscard]] const config::TypedSection<OnboardConfig>& onboardSchema();
}  // namespace snbv
