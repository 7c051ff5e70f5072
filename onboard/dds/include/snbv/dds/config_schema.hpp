#pragma once
#include "snbv/config/schema.hpp"
#include "snbv/dds/config.hpp"

namespace snbv::dds {
/// Schema of the `dds:` section (see DdsConfig for the meaning of each key).
[[nodiscard]] const config::TypedSection<DdsConfig>& ddsSchema();
}  // namespace snbv::dds
