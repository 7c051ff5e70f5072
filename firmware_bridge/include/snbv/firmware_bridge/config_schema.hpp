#pragma once
#include "snbv/config/schema.hpp"
#include "snbv/firmware_bridge/config.hpp"

namespace snbv {
[[nodiscard]] const config::TypedSection<LinkConfig>& linkSchema();
}  // namespace snbv
