#pragma once
/// The service's topology parameters: one row per thread (period, per-cycle budget, CPU,
/// priority) and the queue depths between them. Plain data. Each key is declared once, in
/// the tables below (snbv/config/keys.hpp); the structs and the schema (config_schema.hpp)
/// come from them.

#include <cstdint>
#include <string>
#include <vector>

#include "snbv/common/logger.hpp"
#include "snbv/config/keys.hpp"

namespace snbv {

/// service.threads.<name>: one thread of the service.
#define SNBV_THREAD_KEYS(KEY, CHOICE, SECTION)                                                      \
  KEY(double, period_s, 0.0, .range(0.0, 10.0).unit("s"),                                           \
      "Cycle period; 0 means the thread runs when its input arrives (frames, trajectory end)")      \
  KEY(double, budget_s, 0.05, .range(0.0001, 10.0).unit("s"),                                       \
      "Per-cycle budget; longer cycles are counted as overruns")                                    \
  KEY(int, cpu, -1, .range(-1, 255), "CPU to pin the thread to; -1 for any")                        \
  KEY(int, priority, 0, .range(0, 99),                                                              \
      "0 for SCHED_OTHER, 1-99 for SCHED_FIFO (needs RLIMIT_RTPRIO; refused is logged, not fatal)") \
  KEY(int, nice, 0, .range(-20, 19),                                                                \
      "Nice value under SCHED_OTHER (negative needs RLIMIT_NICE; refused is logged, not fatal)")

struct ThreadConfig {
  SNBV_CONFIG_MEMBERS(SNBV_THREAD_KEYS)
};

/// service.threads: the service's threads, one row each; each row's defaults here.
#define SNBV_THREADS_KEYS(KEY, CHOICE, SECTION)                                                              \
  SECTION(ThreadConfig, ingest, (ThreadConfig{0.0, 0.030, -1, 0, 0}), threadSchema()) /* frames + mapping */ \
  SECTION(ThreadConfig, planning, (ThreadConfig{0.0, 0.500, -1, 0, 0}),                                      \
          threadSchema()) /* at trajectory end */                                                            \
  SECTION(ThreadConfig, control, (ThreadConfig{0.02, 0.002, -1, 0, 0}),                                      \
          threadSchema()) /* setpoints, 50 Hz */                                                             \
  SECTION(ThreadConfig, telemetry, (ThreadConfig{0.1, 0.010, -1, 0, 0}),                                     \
          threadSchema()) /* status, log, 10 Hz */

struct ThreadsConfig {
  SNBV_CONFIG_MEMBERS(SNBV_THREADS_KEYS)
};

/// Where a camera frame's pose T_W_C comes from.
enum class FramePoseSource : std::uint8_t {
  kAutopilot,  ///< T_W_B at the frame's stamp from the autopilot's pose stream, times T_B_C
  kFrame,      ///< the frame's own T_W_C (in-process SIL that knows it; tests)
};

/// service.frame_pose: the camera frames' poses from the autopilot (link: LOCAL_POSITION_NED
/// + ATTITUDE_QUATERNION stamped through TIMESYNC; firmware_bridge/pose_history.hpp).
/// T_B_C defaults: 0.1 m ahead, looking forward (the SIL vehicle's mount).
#define SNBV_FRAME_POSE_KEYS(KEY, CHOICE, SECTION)                                                        \
  CHOICE(FramePoseSource, source, FramePoseSource::kAutopilot,                                            \
         ({{"autopilot", FramePoseSource::kAutopilot}, {"frame", FramePoseSource::kFrame}}),              \
         "autopilot: T_W_C = T_W_B at the frame's stamp (interpolated from LOCAL_POSITION_NED + "         \
         "ATTITUDE_QUATERNION, clock mapped by TIMESYNC) x T_B_C; frame: the frame's own pose")           \
  KEY(config::Doubles<3>, camera_p_B_m, (config::Doubles<3>{0.1, 0.0, 0.0}), .range(-5.0, 5.0).unit("m"), \
      "T_B_C translation: the depth camera's optical centre in the body frame (FLU) [x, y, z]")           \
  KEY(config::Doubles<4>, camera_q_B_wxyz, (config::Doubles<4>{0.5, -0.5, 0.5, -0.5}), .range(-1.0, 1.0), \
      "T_B_C rotation (unit quaternion w, x, y, z): optical frame (x right, y down, z forward) in "       \
      "the body frame; [0.5, -0.5, 0.5, -0.5] looks along the body's x axis")                             \
  KEY(int, history_samples, 256, .range(8, 100000).unit("samples"),                                       \
      "Pose samples kept per stream (positions, attitudes); frames older than the oldest are dropped")    \
  KEY(double, max_gap_s, 0.25, .range(0.01, 5.0).unit("s"),                                               \
      "A frame whose two nearest pose samples are further apart than this is dropped (stream gap)")       \
  KEY(double, wait_s, 0.15, .range(0.0, 2.0).unit("s"),                                                   \
      "A frame newer than the newest pose sample waits this long for the stream, then is dropped")

struct FramePoseConfig {
  SNBV_CONFIG_MEMBERS(SNBV_FRAME_POSE_KEYS)
};

/// service: threads, queues, logging and state.
#define SNBV_SERVICE_KEYS(KEY, CHOICE, SECTION)                                                             \
  SECTION(ThreadsConfig, threads, {}, threadsSchema())                                                      \
  SECTION(FramePoseConfig, frame_pose, {}, framePoseSchema())                                               \
  KEY(std::vector<std::string>, targets, (std::vector<std::string>{"person"}),                              \
      .items(1, 8).oneOf(targetClasses()), "COCO classes to find and acquire, in this order")               \
  KEY(int, frame_queue_depth, 4, .range(1, 64).unit("frames"),                                              \
      "Frames waiting for the mapping thread; a frame arriving at a full queue is dropped and counted")     \
  KEY(int, rgb_max_width_px, 640, .range(16, 4096).unit("px"),                                              \
      "Widest instance-mask image a frame slot holds (larger frames are rejected and counted)")             \
  KEY(int, rgb_max_height_px, 480, .range(16, 4096).unit("px"),                                             \
      "Tallest instance-mask image a frame slot holds")                                                     \
  KEY(double, max_frame_age_s, 0.5, .range(0.01, 10.0).unit("s"),                                           \
      "A frame older than this when the mapping thread reaches it is dropped and counted")                  \
  KEY(double, replan_lead_s, 0.0, .range(0.0, 10.0).unit("s"),                                              \
      "Plan when this little of the flown trajectory is left (0: at its end)")                              \
  KEY(double, hold_retry_s, 0.5, .range(0.01, 60.0).unit("s"),                                              \
      "After a plan that found nothing to fly (hold), plan again this much later")                          \
  KEY(double, stall_timeout_s, 1.0, .range(0.05, 60.0).unit("s"),                                           \
      "A thread silent this long is stuck: the systemd watchdog is no longer fed")                          \
  KEY(double, mesh_period_s, 5.0, .range(0.0, 3600.0).unit("s"),                                            \
      "Map mesh to telemetry this often (0: never)")                                                        \
  KEY(int, mesh_max_blocks, 4096, .range(1, 1048576).unit("blocks"),                                        \
      "Blocks of the copy of the map the mesh is built from (block_voxels^3 * 16 B each); more are left "   \
      "out, "                                                                                               \
      "counted")                                                                                            \
  KEY(double, mesh_slice_s, 0.003, .range(0.0005, 1.0).unit("s"),                                           \
      "Mesh work per telemetry cycle: copy steps under the map lock (64 blocks each), then marching cubes") \
  KEY(int, log_queue_records, 1024, .range(16, 1048576).unit("records"),                                    \
      "Log records buffered between drains; overflow is dropped and counted")                               \
  CHOICE(LogLevel, log_level, LogLevel::kInfo,                                                              \
         ({{"debug", LogLevel::kDebug},                                                                     \
           {"info", LogLevel::kInfo},                                                                       \
           {"warn", LogLevel::kWarn},                                                                       \
           {"error", LogLevel::kError}}),                                                                   \
         "Least severe level logged")                                                                       \
  KEY(int, memory_max_mib, 1536, .range(64, 1048576).unit("MiB"),                                           \
      "Memory ceiling: everything config sizes (map pool, planning grids, frames, mesh copy) plus 128 MiB " \
      "must fit below it; the unit's MemoryMax (systemd/snbv-onboard.service)")                             \
  KEY(std::string, state_dir, "/var/lib/snbv", .items(1, 200),                                              \
      "Directory for map snapshots (the unit's StateDirectory); made at start if missing, locked while "    \
      "the service runs (one instance per vehicle)")                                                        \
  KEY(std::string, snapshot_file, "map.snbvmap", .items(1, 50),                                             \
      "Map snapshot file name inside state_dir (no slash)")                                                 \
  KEY(bool, load_snapshot, true, , "At start-up, load the map snapshot in state_dir if there is one")       \
  KEY(bool, save_snapshot, true, , "On SIGTERM/SIGINT, save the map snapshot (atomically) into state_dir")

struct ServiceConfig {
  SNBV_CONFIG_MEMBERS(SNBV_SERVICE_KEYS)
};

}  // namespace snbv
