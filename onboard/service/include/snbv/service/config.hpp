#pragma once
/// The service's topology parameters: one row per thread (period, per-cycle budget, CPU,
/// priority) and the queue depths between them. Plain data; schema in config_schema.hpp.

#include <cstdint>
#include <string>

#include "snbv/common/logger.hpp"

namespace snbv {

struct ThreadConfig {
  double period_s = 0.0;   ///< 0: triggered by its input queue instead of a timer
  double budget_s = 0.05;  ///< per-cycle budget; a longer cycle is counted as an overrun
  int cpu = -1;            ///< CPU to pin to; -1 leaves it to the scheduler
  int priority = 0;        ///< 0: SCHED_OTHER; 1-99: SCHED_FIFO priority
};

struct ThreadsConfig {
  ThreadConfig ingest{0.0, 0.030, -1, 0};        ///< frame ingest + mapping (per frame)
  ThreadConfig planning{0.0, 0.500, -1, 0};      ///< replans when the map changed
  ThreadConfig control{0.02, 0.002, -1, 0};      ///< setpoint stream to the autopilot (50 Hz)
  ThreadConfig telemetry{0.1, 0.010, -1, 0};     ///< DDS telemetry and log drain (10 Hz)
};

struct ServiceConfig {
  ThreadsConfig threads;
  int frame_queue_depth = 4;        ///< frames waiting for the mapping thread
  int log_queue_records = 1024;     ///< log records buffered between drains
  LogLevel log_level = LogLevel::kInfo;
  std::string state_dir = "/var/lib/snbv";  ///< map snapshots (systemd StateDirectory)
};

}  // namespace snbv
