find_package(PkgConfig REQUIRED)
pkg_check_modules(SYSTEMD REQUIRED IMPORTED_TARGET libsystemd)

snbv_module(service
  SOURCES src/config_schema.cpp src/cycle_stats.cpp src/health.cpp src/systemd_notifier.cpp src/pipeline.cpp
          src/budget.cpp src/state_dir.cpp src/frame_queue.cpp src/telemetry.cpp src/service.cpp src/ingest_loop.cpp src/planning_loop.cpp
          src/control_loop.cpp src/telemetry_loop.cpp src/shutdown_signal.cpp src/mesh_mirror.cpp
  PUBLIC_DEPS snbv::common snbv::config snbv::perception snbv::mapping snbv::planning
              snbv::firmware_bridge
  PRIVATE_DEPS PkgConfig::SYSTEMD)
