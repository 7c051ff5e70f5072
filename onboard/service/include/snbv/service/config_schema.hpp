#pragma once
#include "snbv/config/schema.hpp"
#include "snbv/service/config.hpp"

namespace snbv {
[[nodiscard]] const config::TypedSection<ServiceConfig>& serviceSchema();
}  // namespace snbv
