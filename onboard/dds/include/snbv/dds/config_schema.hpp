#pragma once
#include "snbv/config/schema.hpp"
#include "snbv/dds/config.hpp"

namespace snbv::dds {
/// Schema of the `dds:` section (see DdsConfig for the meaning of each key).
[[nodiscard]] const config::TypedSection<DdsConfig>& ddsSchema();
/// "" when `name` is a usable ROS 2 topic name ([A-Za-z0-9_/], no "//", not ending in '/'),
/// else what is wrong with it.
[[nodiscard]] std::string rosTopicProblem(const std::string& name);
}  // namespace snbv::dds
