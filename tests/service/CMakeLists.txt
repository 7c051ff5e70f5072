snbv_test(service_test
  SOURCES cycle_stats_test.cpp counters_test.cpp health_test.cpp notifier_test.cpp latest_test.cpp service_config_test.cpp
          mesh_mirror_test.cpp pipeline_test.cpp
  DEPS snbv::onboard_config snbv::config)
target_compile_definitions(service_test PRIVATE SNBV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The unit must pass `systemd-analyze verify` with no output at all (it exits 0 even on
# errors) and keep `systemd-analyze security --offline=true` exposure at or below 3.0.
add_test(NAME systemd_unit
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_systemd_unit.sh ${PROJECT_SOURCE_DIR}/systemd/snbv-onboard.service
          $<TARGET_FILE:snbv_onboard> 3.0)

# Everything below flies the SIL world (Embree camera, emulated autopilot).
if(SNBV_BUILD_SIL)
  # Test and benchmark support: the SIL world (camera, dynamics, emulated autopilot on the
  # emulated CAN bus) in real time on its own thread.
  add_library(snbv_service_sil_world STATIC support/sil_world.cpp)
  target_include_directories(snbv_service_sil_world PUBLIC support)
  target_link_libraries(snbv_service_sil_world PUBLIC snbv::sim_hil snbv::sim_autopilot snbv::onboard_config
                      PRIVATE snbv::sim_mission snbv_warnings)
  target_compile_definitions(snbv_service_sil_world PRIVATE SNBV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

  snbv_test(service_sil_test SOURCES service_sil_test.cpp DEPS snbv_service_sil_world snbv::config)
  target_compile_definitions(service_sil_test PRIVATE SNBV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

  # Frames as a camera stack delivers them: poses from the autopilot's stream, system-time
  # stamps over DDS (loopback), the frame-age rule in one clock.
  snbv_test(service_frame_pose_test SOURCES frame_pose_test.cpp ${PROJECT_SOURCE_DIR}/tests/dds/tsan_suppressions.cpp
    DEPS snbv_service_sil_world snbv::dds snbv::config)
  target_include_directories(service_frame_pose_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/dds)
  target_compile_definitions(service_frame_pose_test PRIVATE SNBV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

  # snbv_onboard as a child process under a fake service manager: READY, STATUS, WATCHDOG
  # cadence, and SIGTERM mid-mission (exit 0, STOPPING=1, snapshot saved and loadable).
  snbv_test(onboard_process_test SOURCES onboard_process_test.cpp DEPS snbv_service_sil_world snbv::config)
  add_dependencies(onboard_process_test snbv_onboard)
  target_compile_definitions(onboard_process_test PRIVATE SNBV_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                             SNBV_ONBOARD_EXE="$<TARGET_FILE:snbv_onboard>")

  # Per-thread cycle times of a real-time SIL mission against their budgets (prints a table;
  # not a CTest test).
  add_executable(snbv_service_benchmark service_benchmark.cpp)
  target_link_libraries(snbv_service_benchmark PRIVATE snbv_warnings snbv_service_sil_world snbv::config snbv::version)
  target_compile_definitions(snbv_service_benchmark PRIVATE SNBV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()

# snbv_onboard as a process against an emulated CAN hub: every accepted config runs below
# its memory budget, one instance per state directory and node, SIGHUP, snapshots kept.
snbv_test(reliability_test SOURCES reliability_test.cpp DEPS snbv::onboard_config snbv::config)
add_dependencies(reliability_test snbv_onboard)
target_include_directories(reliability_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/firmware_bridge)
target_compile_definitions(reliability_test PRIVATE SNBV_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           SNBV_ONBOARD_EXE="${SNBV_ONBOARD_EXEC}")
