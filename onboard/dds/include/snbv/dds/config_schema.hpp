#pragma once
#include "snbv/config/schema.hpp"
#include "snbv/dds/config.hpp"

namespace snbv::dds {
/// The largest DDS domain id: the RTPS port formula (7400 + 250 × id + offsets) must stay
/// below 65536 (ROS 2 "About Domain ID": 232 at most; Cyclone refuses 233: "port numbers
/// out of range").
inline constexpr int kMaxDomainId = 232;
/// The largest domain id with DDS Security: Cyclone's access-control plugin reads the
/// governance/permissions documents against the OMG DDS-Security XSD (DomainId 0..230) and
/// refuses larger ids.
inline constexpr int kMaxSecureDomainId = 230;

/// Schema of the `dds:` section (see DdsConfig for the meaning of each key).
[[nodiscard]] const config::TypedSection<DdsConfig>& ddsSchema();
/// "" when `name` is a usable ROS 2 topic name ([A-Za-z0-9_/], no "//", not ending in '/'),
/// else what is wrong with it.
[[nodiscard]] std::string rosTopicProblem(const std::string& name);
/// "" when `name` is usable as an interface name or address in Cyclone's XML ([A-Za-z0-9_.:-]).
[[nodiscard]] std::string networkNameProblem(const std::string& name);
/// "" when dds.domain_id is one Cyclone accepts (≤ kMaxSecureDomainId with security), else why not.
[[nodiscard]] std::string domainIdProblem(const DdsConfig& config);
/// "" when the local-only camera domain is valid and not dds.domain_id, else why not.
[[nodiscard]] std::string cameraDomainProblem(const DdsConfig& config);
}  // namespace snbv::dds
