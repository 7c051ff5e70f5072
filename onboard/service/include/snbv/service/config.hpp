#pragma once
/// The service's topology parameters: one row per thread (period, per-cycle budget, CPU,
/// priority) and the queue depths between them. Plain data; schema in config_schema.hpp.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "snbv/common/logger.hpp"

namespace snbv {

struct ThreadConfig {
  double period_s = 0.0;   ///< 0: triggered by its input (frames, trajectory end) instead of a timer
  double budget_s = 0.05;  ///< per-cycle budget; a longer cycle is counted as an overrun
  int cpu = -1;            ///< CPU to pin to; -1 leaves it to the scheduler
  int priority = 0;        ///< 0: SCHED_OTHER; 1-99: SCHED_FIFO priority (needs RLIMIT_RTPRIO)
  int nice = 0;            ///< SCHED_OTHER nice value, -20..19 (negative needs RLIMIT_NICE)
};

struct ThreadsConfig {
  ThreadConfig ingest{0.0, 0.030, -1, 0, 0};     ///< frame ingest + mapping (per frame)
  ThreadConfig planning{0.0, 0.500, -1, 0, 0};   ///< replans when the trajectory ends
  ThreadConfig control{0.02, 0.002, -1, 0, 0};   ///< setpoint stream to the autopilot (50 Hz)
  ThreadConfig telemetry{0.1, 0.010, -1, 0, 0};  ///< telemetry, status, watchdog, log drain (10 Hz)
};

/// Where a camera frame's pose T_W_C comes from.
enum class FramePoseSource : std::uint8_t {
  kAutopilot,  ///< T_W_B at the frame's stamp from the autopilot's pose stream, times T_B_C
  kFrame,      ///< the frame's own T_W_C (in-process SIL that knows it; tests)
};

/// The camera frames' poses from the autopilot (link: LOCAL_POSITION_NED + ATTITUDE_QUATERNION
/// stamped through TIMESYNC; firmware_bridge/pose_history.hpp).
struct FramePoseConfig {
  FramePoseSource source = FramePoseSource::kAutopilot;
  /// T_B_C: the depth camera's optical frame (x right, y down, z forward) in the body frame
  /// (FLU). Default: 0.1 m ahead, looking forward (the SIL vehicle's mount).
  std::array<double, 3> camera_p_B_m{0.1, 0.0, 0.0};
  std::array<double, 4> camera_q_B_wxyz{0.5, -0.5, 0.5, -0.5};
  int history_samples = 256;  ///< per stream (position, attitude): 5 s at 50 Hz
  double max_gap_s = 0.25;    ///< samples around a stamp further apart than this: no pose (counted)
  double wait_s = 0.15;       ///< a frame newer than the newest pose waits at most this long for the stream
};

struct ServiceConfig {
  ThreadsConfig threads;
  FramePoseConfig frame_pose;
  /// COCO classes to find and acquire, in this order (the mission).
  std::vector<std::string> targets{"person"};
  int frame_queue_depth = 4;   ///< frames waiting for the mapping thread
  int rgb_max_width_px = 640;  ///< largest instance-mask image a frame slot holds
  int rgb_max_height_px = 480;
  double max_frame_age_s = 0.5;  ///< a frame older than this when its turn comes is dropped
  double replan_lead_s = 0.0;    ///< plan when this little of the trajectory is left
  double hold_retry_s = 0.5;     ///< after a plan that found nothing, wait this long
  double stall_timeout_s = 1.0;  ///< a thread silent this long is stuck (watchdog withheld)
  double mesh_period_s = 5.0;    ///< map mesh to telemetry this often (0: never)
  int mesh_max_blocks = 4096;    ///< blocks the mesh's copy of the map holds (n³ · 16 B each)
  double mesh_slice_s = 0.003;   ///< mesh work per telemetry cycle (copy steps, then building)
  int log_queue_records = 1024;  ///< log records buffered between drains
  LogLevel log_level = LogLevel::kInfo;
  int memory_max_mib = 1536;                  ///< memory ceiling for what config sizes (the unit's MemoryMax)
  std::string state_dir = "/var/lib/snbv";    ///< map snapshots (systemd StateDirectory)
  std::string snapshot_file = "map.snbvmap";  ///< snapshot name inside state_dir
  bool load_snapshot = true;                  ///< start from the snapshot in state_dir if there is one
  bool save_snapshot = true;                  ///< save the map there on SIGTERM/SIGINT
};

}  // namespace snbv
