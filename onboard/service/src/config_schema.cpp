#include "snbv/service/config_schema.hpp"

#include "snbv/dds/config_schema.hpp"

#include "snbv/msgs/coco.hpp"

namespace snbv {

namespace {

std::vector<std::string> targetClasses() {
  std::vector<std::string> names;
  for (const auto name : classNames().subspan(1)) names.emplace_back(name);  // not background
  return names;
}

const config::TypedSection<ThreadConfig>& threadSchema() {
  static const auto schema = [] {
    config::TypedSection<ThreadConfig> s("thread", "One thread of the service");
    SNBV_CONFIG_ENTRIES(s, SNBV_THREAD_KEYS);
    s.addCheck("budget_s", "budget_s at most period_s for a periodic thread", [](const ThreadConfig& t) {
      return t.period_s == 0.0 || t.budget_s <= t.period_s ? std::string()
                                                            : std::string("budget exceeds the period");
    });
    return s;
  }();
  return schema;
}

const config::TypedSection<ThreadsConfig>& threadsSchema() {
  static const auto schema = [] {
    config::TypedSection<ThreadsConfig> s("threads", "The service's threads, one row each");
    SNBV_CONFIG_ENTRIES(s, SNBV_THREADS_KEYS);
    return s;
  }();
  return schema;
}

}  // namespace

namespace {

const config::TypedSection<FramePoseConfig>& framePoseSchema() {
  static const auto schema = [] {
    config::TypedSection<FramePoseConfig> s("frame_pose", "Camera frame poses from the autopilot's stream");
    SNBV_CONFIG_ENTRIES(s, SNBV_FRAME_POSE_KEYS);
    s.addCheck("camera_q_B_wxyz", "a unit quaternion", [](const FramePoseConfig& c) {
      double n2 = 0.0;
      for (const double v : c.camera_q_B_wxyz) n2 += v * v;
      return n2 > 0.98 && n2 < 1.02 ? std::string() : std::string("its norm is not 1");
    });
    return s;
  }();
  return schema;
}

}  // namespace

const config::TypedSection<ServiceConfig>& serviceSchema() {
  static const auto schema = [] {
    config::TypedSection<ServiceConfig> s("service", "Threads, queues, logging and state");
    SNBV_CONFIG_ENTRIES(s, SNBV_SERVICE_KEYS);
    s.addCheck("snapshot_file", "a file name without '/'", [](const ServiceConfig& c) {
      return c.snapshot_file.find('/') == std::string::npos ? std::string() : std::string("contains '/'");
    });
    s.addCheck("stall_timeout_s", "stall_timeout_s above every thread's period and budget", [](const ServiceConfig& c) {
      for (const ThreadConfig* t : {&c.threads.ingest, &c.threads.planning, &c.threads.control, &c.threads.telemetry}) {
        if (t->period_s >= c.stall_timeout_s || t->budget_s >= c.stall_timeout_s) {
          return std::string("a thread's period or budget is not below stall_timeout_s");
        }
      }
      return std::string();
    });
    return s;
  }();
  return schema;
}

}  // namespace snbv

#include "snbv/firmware_bridge/config_schema.hpp"
#include "snbv/service/budget.hpp"
#include "snbv/mapping/config_schema.hpp"
#include "snbv/perception/config_schema.hpp"
#include "snbv/planning/config_schema.hpp"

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
                            ? std::string("service.frame_pose.source 'frame' with DDS camera input: DDS frames carry "
                                          "no pose, they would all be fused at the identity")
                            : std::string();
               });
    addBudgetChecks(s);
    return s;
  }();
  return schema;
}

}  // namespace snbv
