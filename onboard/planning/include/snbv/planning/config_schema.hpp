#pragma once
#include "snbv/config/schema.hpp"
#include "snbv/planning/config.hpp"

namespace snbv {
[[nodiscard]] const config::TypedSection<PlanningConfig>& planningSchema();
}  // namespace snbv
