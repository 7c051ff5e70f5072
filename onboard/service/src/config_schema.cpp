#include "snbv/service/config_schema.hpp"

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

SNBV_CONFIG_SCHEMA(threadsSchema, ThreadsConfig, SNBV_THREADS_KEYS, "threads",
                   "The service's threads, one row each")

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
    s.addCheck("stall_timeout_s", "stall_timeout_s above every thread's period and budget",
               [](const ServiceConfig& c) {
                 for (const ThreadConfig* t :
                      {&c.threads.ingest, &c.threads.planning, &c.threads.control, &c.threads.telemetry}) {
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
