#include "snbv/service/load_config.hpp"

#include "snbv/planning/config_schema.hpp"
#include "snbv/service/config_schema.hpp"

namespace snbv {

Result<OnboardConfig, config::ConfigError> loadOnboardConfig(const std::string& onboard_path,
                                                            const std::string& planner_path) {
  OnboardConfig c;
  if (!planner_path.empty()) {
    auto p = config::loadFileInto(planner_path, planningSchema(), &c.planning);
    if (!p) return Err{p.error()};
  }
  auto o = config::loadFileInto(onboard_path, onboardSchema(), &c);
  if (!o) return Err{o.error()};
  return c;
}

}  // namespace snbv
