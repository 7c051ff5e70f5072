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
    s.add("period_s", &ThreadConfig::period_s)
        .range(0.0, 10.0)
        .unit("s")
        .doc("Cycle period; 0 means the thread runs when its input arrives");
    s.add("budget_s", &ThreadConfig::budget_s)
        .range(0.0001, 10.0)
        .unit("s")
        .doc("Per-cycle budget; longer cycles are counted as overruns");
    s.add("cpu", &ThreadConfig::cpu).range(-1, 255).doc("CPU to pin the thread to; -1 for any");
    s.add("priority", &ThreadConfig::priority)
        .range(0, 99)
        .doc("0 for SCHED_OTHER, 1-99 for SCHED_FIFO (needs RLIMIT_RTPRIO; refused is logged, not fatal)");
    s.add("nice", &ThreadConfig::nice)
        .range(-20, 19)
        .doc("Nice value under SCHED_OTHER (negative needs RLIMIT_NICE; refused is logged, not fatal)");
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

namespace {

const config::TypedSection<FramePoseConfig>& framePoseSchema() {
  static const auto schema = [] {
    config::TypedSection<FramePoseConfig> s("frame_pose", "Camera frame poses from the autopilot's stream");
    s.addChoice("source", &FramePoseConfig::source,
                {{"autopilot", FramePoseSource::kAutopilot}, {"frame", FramePoseSource::kFrame}})
        .doc(
            "autopilot: T_W_C = T_W_B at the frame's stamp (interpolated from LOCAL_POSITION_NED + "
            "ATTITUDE_QUATERNION, clock mapped by TIMESYNC) x T_B_C; frame: the frame's own pose");
    s.add("camera_p_B_m", &FramePoseConfig::camera_p_B_m)
        .range(-5.0, 5.0)
        .unit("m")
        .doc("T_B_C translation: the depth camera's optical centre in the body frame (FLU) [x, y, z]");
    s.add("camera_q_B_wxyz", &FramePoseConfig::camera_q_B_wxyz)
        .range(-1.0, 1.0)
        .doc(
            "T_B_C rotation (unit quaternion w, x, y, z): optical frame (x right, y down, z forward) in "
            "the body frame; [0.5, -0.5, 0.5, -0.5] looks along the body's x axis");
    s.add("history_samples", &FramePoseConfig::history_samples)
        .range(8, 100000)
        .unit("samples")
        .doc("Pose samples kept per stream (positions, attitudes); frames older than the oldest are dropped");
    s.add("max_gap_s", &FramePoseConfig::max_gap_s)
        .range(0.01, 5.0)
        .unit("s")
        .doc("A frame whose two nearest pose samples are further apart than this is dropped (stream gap)");
    s.add("wait_s", &FramePoseConfig::wait_s)
        .range(0.0, 2.0)
        .unit("s")
        .doc("A frame newer than the newest pose sample waits this long for the stream, then is dropped");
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
    s.addSection("threads", &ServiceConfig::threads, threadsSchema());
    s.addSection("frame_pose", &ServiceConfig::frame_pose, framePoseSchema());
    s.add("targets", &ServiceConfig::targets)
        .items(1, 8)
        .oneOf(targetClasses())
        .doc("COCO classes to find and acquire, in this order");
    s.add("frame_queue_depth", &ServiceConfig::frame_queue_depth)
        .range(1, 64)
        .unit("frames")
        .doc(
            "Frames waiting for the mapping thread; a frame arriving at a full queue is dropped and counted");
    s.add("rgb_max_width_px", &ServiceConfig::rgb_max_width_px)
        .range(16, 4096)
        .unit("px")
        .doc("Widest instance-mask image a frame slot holds (larger frames are rejected and counted)");
    s.add("rgb_max_height_px", &ServiceConfig::rgb_max_height_px)
        .range(16, 4096)
        .unit("px")
        .doc("Tallest instance-mask image a frame slot holds");
    s.add("max_frame_age_s", &ServiceConfig::max_frame_age_s)
        .range(0.01, 10.0)
        .unit("s")
        .doc("A frame older than this when the mapping thread reaches it is dropped and counted");
    s.add("replan_lead_s", &ServiceConfig::replan_lead_s)
        .range(0.0, 10.0)
        .unit("s")
        .doc("Plan when this little of the flown trajectory is left (0: at its end)");
    s.add("hold_retry_s", &ServiceConfig::hold_retry_s)
        .range(0.01, 60.0)
        .unit("s")
        .doc("After a plan that found nothing to fly (hold), plan again this much later");
    s.add("stall_timeout_s", &ServiceConfig::stall_timeout_s)
        .range(0.05, 60.0)
        .unit("s")
        .doc("A thread silent this long is stuck: the systemd watchdog is no longer fed");
    s.add("mesh_period_s", &ServiceConfig::mesh_period_s)
        .range(0.0, 3600.0)
        .unit("s")
        .doc("Map mesh to telemetry this often (0: never)");
    s.add("mesh_max_blocks", &ServiceConfig::mesh_max_blocks)
        .range(1, 1048576)
        .unit("blocks")
        .doc(
            "Blocks of the copy of the map the mesh is built from (block_voxels^3 * 16 B each); more are "
            "left out, counted");
    s.add("mesh_slice_s", &ServiceConfig::mesh_slice_s)
        .range(0.0005, 1.0)
        .unit("s")
        .doc(
            "Mesh work per telemetry cycle: copy steps under the map lock (64 blocks each), then marching "
            "cubes");
    s.add("log_queue_records", &ServiceConfig::log_queue_records)
        .range(16, 1048576)
        .unit("records")
        .doc("Log records buffered between drains; overflow is dropped and counted");
    s.addChoice("log_level", &ServiceConfig::log_level,
                {{"debug", LogLevel::kDebug},
                 {"info", LogLevel::kInfo},
                 {"warn", LogLevel::kWarn},
                 {"error", LogLevel::kError}})
        .doc("Least severe level logged");
    s.add("memory_max_mib", &ServiceConfig::memory_max_mib)
        .range(64, 1048576)
        .unit("MiB")
        .doc(
            "Memory ceiling: everything config sizes (map pool, planning grids, frames, mesh copy) plus 128 "
            "MiB "
            "must fit below it; the unit's MemoryMax (systemd/snbv-onboard.service)");
    s.add("state_dir", &ServiceConfig::state_dir)
        .items(1, 200)
        .doc(
            "Directory for map snapshots (the unit's StateDirectory); made at start if missing, locked while "
            "the service runs (one instance per vehicle)");
    s.add("snapshot_file", &ServiceConfig::snapshot_file)
        .items(1, 50)
        .doc("Map snapshot file name inside state_dir (no slash)");
    s.add("load_snapshot", &ServiceConfig::load_snapshot)
        .doc("At start-up, load the map snapshot in state_dir if there is one");
    s.add("save_snapshot", &ServiceConfig::save_snapshot)
        .doc("On SIGTERM/SIGINT, save the map snapshot (atomically) into state_dir");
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

#include "snbv/firmware_bridge/config_schema.hpp"
#include "snbv/mapping/config_schema.hpp"
#include "snbv/perception/config_schema.hpp"
#include "snbv/planning/config_schema.hpp"
#include "snbv/service/budget.hpp"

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

}  // namespace snbv
