#include "snbv/onboard_config/onboard_config.hpp"

#include "snbv/dds/config_schema.hpp"
#include "snbv/firmware_bridge/config_schema.hpp"
#include "snbv/mapping/config_schema.hpp"
#include "snbv/perception/config_schema.hpp"
#include "snbv/planning/config_schema.hpp"
#include "snbv/service/budget.hpp"
#include "snbv/service/config_schema.hpp"

namespace snbv {

const config::TypedSection<OnboardConfig>& onboardSchema() {
  static const auto schema = [] {
    config::TypedSection<OnboardConfig> s("onboard", "The onboard service");
    s.addSection("perception", &OnboardConfig::perception, perceptionSchema());
    s.addSection("mapping", &OnboardConfig::mapping, mappingSchema());
    s.addSection("planning", &OnboardConfig::planning, planningSchema());
    s.addSection("link", &OnboardConfig::link, linkSchema());
    s.addSection("service", &OnboardConfig::service, serviceSchema());
    s.addSection("dds", &OnboardConfig::dds, dds::ddsSchema());
    // Camera frames over DDS carry no pose (a driver does not know it): "frame" would fuse
    // every one of them at the identity.
    s.addCheck("service", "service.frame_pose.source: autopilot while dds.enabled (DDS frames carry no pose)",
               [](const OnboardConfig& c) {
                 return c.dds.enabled && c.service.frame_pose.source == FramePoseSource::kFrame
                            ? std::string(
                                  "service.frame_pose.source 'frame' with DDS camera input: DDS frames carry "
                                  "no pose, they would all be fused at the identity")
                            : std::string();
               });
    addBudgetChecks(s);
    return s;
  }();
  return schema;
}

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

Result<config::Loaded, config::ConfigError> checkOnboardConfig(const OnboardConfig& c,
                                                               const std::string& source) {
  for (const auto& check : onboardSchema().checks()) {
    if (std::string problem = check.test(&c); !problem.empty()) {
      config::ConfigError e;
      e.kind = config::ErrorKind::kOutOfRange;
      e.file = source;
      e.key = check.key;
      e.problem = std::move(problem);
      e.allowed = check.rule;
      return Err{std::move(e)};
    }
  }
  return config::Loaded{};
}

}  // namespace snbv
