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
  const PlannerKind planner_kind = c.planning.kind;
  auto o = config::loadFileInto(onboard_path, onboardSchema(), &c);
  if (!o) return Err{o.error()};
  // The onboard file may override any planner constant but not which planner it is: a
  // `planning.kind` other than the planner file's would fly one planner with another's
  // constants (it used to, silently).
  if (!planner_path.empty() && c.planning.kind != planner_kind) {
    config::ConfigError e;
    e.kind = config::ErrorKind::kOutOfRange;
    e.file = onboard_path;
    e.key = "planning.kind";
    e.problem = "differs from the kind of the planner file " + planner_path;
    e.allowed = "no planning.kind here, or the planner file's own; choose the planner with its file";
    return Err{std::move(e)};
  }
  return c;
}

}  // namespace snbv
