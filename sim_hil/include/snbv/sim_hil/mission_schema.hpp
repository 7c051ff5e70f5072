#pragma once
#include "snbv/config/schema.hpp"
#include "snbv/sim_hil/mission_config.hpp"

namespace snbv::sim {
[[nodiscard]] const config::TypedSection<MissionConfig>& missionSchema();
}  // namespace snbv::sim
