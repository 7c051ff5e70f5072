snbv_test(service_test
  SOURCES cycle_stats_test.cpp health_test.cpp notifier_test.cpp
  DEPS snbv::service)

# The unit must pass `systemd-analyze verify` with no output at all (it exits 0 even on
# errors) and keep `systemd-analyze security --offline=true` exposure at or below 3.0.
add_test(NAME systemd_unit
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_systemd_unit.sh ${PROJECT_SOURCE_DIR}/systemd/snbv-onboard.service
          $<TARGET_FILE:snbv_onboard> 3.0)
