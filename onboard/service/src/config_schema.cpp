#include "snbv/service/config_schema.hpp"

namespace snbv {

namespace {

const config::TypedSection<ThreadConfig>& threadSchema() {
  static const auto schema = [] {
    config::TypedSection<ThreadConfig> s("thread", "One thread of the service");
    s.add("period_s", &ThreadConfig::period_s).range(0.0, 10.0).unit("s")
        .doc("Cycle period; 0 means the thread runs when its input arrives");
    s.add("budget_s", &ThreadConfig::budget_s).range(0.0001, 10.0).unit("s")
        .doc("Per-cycle budget; longer cycles are counted as overruns");
    s.add("cpu", &ThreadConfig::cpu).range(-1, 255).doc("CPU to pin the thread to; -1 for any");
    s.add("priority", &ThreadConfig::priority).range(0, 99)
        .doc("0 for SCHED_OTHER, 1-99 for SCHED_FIFO");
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
    s.addSection("ingest", &ThreadsConfig::ingest, threadSchema());
    s.addSection("planning", &ThreadsConfig::planning, threadSchema());
    s.addSection("control", &ThreadsConfig::control, threadSchema());
    s.addSection("telemetry", &ThreadsConfig::telemetry, threadSchema());
    return s;
  }();
  return schema;
}

}  // namespace

const config::TypedSection<ServiceConfig>& serviceSchema() {
  static const auto schema = [] {
    config::TypedSection<ServiceConfig> s("service", "Threads, queues, logging and state");
    s.addSection("threads", &ServiceConfig::threads, threadsSchema());
    s.add("frame_queue_depth", &ServiceConfig::frame_queue_depth).range(1, 64).unit("frames")
        .doc("Frames waiting for the mapping thread; a frame arriving at a full queue is dropped and counted");
    s.add("log_queue_records", &ServiceConfig::log_queue_records).range(16, 1048576).unit("records")
        .doc("Log records buffered between drains; overflow is dropped and counted");
    s.addChoice("log_level", &ServiceConfig::log_level,
                {{"debug", LogLevel::kDebug}, {"info", LogLevel::kInfo},
                 {"warn", LogLevel::kWarn}, {"error", LogLevel::kError}})
        .doc("Least severe level logged");
    s.add("state_dir", &ServiceConfig::state_dir).items(1, 255)
        .doc("Directory for map snapshots (the unit's StateDirectory)");
    return s;
  }();
  return schema;
}

}  // namespace snbv

#include "snbv/firmware_bridge/config_schema.hpp"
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
    return s;
  }();
  return schema;
}

}  // namespace snbv
