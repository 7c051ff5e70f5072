snbv_test(firmware_bridge_test
  SOURCES dronecan_test.cpp mavlink_test.cpp transport_test.cpp link_test.cpp
  DEPS snbv::firmware_bridge)

snbv_test(sim_autopilot_test
  SOURCES autopilot_sil_test.cpp
  DEPS snbv::sim_autopilot snbv::firmware_bridge)

snbv_test(candump_test
  SOURCES candump_test.cpp
  DEPS snbv::firmware_bridge)
add_dependencies(candump_test snbv_candump)
target_compile_definitions(candump_test PRIVATE
  SNBV_CANDUMP_EXE="$<TARGET_FILE:snbv_candump>"
  SNBV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
