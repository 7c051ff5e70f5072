#pragma once
#include "snbv/config/schema.hpp"
#include "snbv/mapping/config.hpp"

namespace snbv {
[[nodiscard]] const config::TypedSection<MappingConfig>& mappingSchema();
}  // namespace snbv
