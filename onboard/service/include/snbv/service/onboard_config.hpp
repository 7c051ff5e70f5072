#pragma once
/// What the onboard service runs: one section per module, as in config/onboard.yaml. The
/// whole file's configuration, with the DDS edge's settings, is OnboardConfig
/// (onboard/app: snbv/onboard_config/onboard_config.hpp), which derives from this.

#include "snbv/firmware_bridge/config.hpp"
#include "snbv/mapping/config.hpp"
#include "snbv/perception/config.hpp"
#include "snbv/planning/config.hpp"
#include "snbv/service/config.hpp"

namespace snbv {

struct OnboardServiceConfig {
  PerceptionConfig perception;
  MappingConfig mapping;
  PlanningConfig planning;
  LinkConfig link;
  ServiceConfig service;
};

}  // namespace snbv
