#pragma once
/// The whole onboard configuration: one section per module, as in config/onboard.yaml.

#include "snbv/dds/config.hpp"
#include "snbv/firmware_bridge/config.hpp"
#include "snbv/mapping/config.hpp"
#include "snbv/perception/config.hpp"
#include "snbv/planning/config.hpp"
#include "snbv/service/config.hpp"

namespace snbv {

struct OnboardConfig {
  PerceptionConfig perception;
  MappingConfig mapping;
  PlanningConfig planning;
  LinkConfig link;
  ServiceConfig service;
  dds::DdsConfig dds;  ///< camera frames in, telemetry out (Cyclone DDS, ROS 2 wire types)
};

}  // namespace snbv
