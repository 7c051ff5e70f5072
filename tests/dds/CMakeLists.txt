snbv_test(dds_test
  SOURCES frames_test.cpp telemetry_test.cpp bad_samples_test.cpp flood_test.cpp config_test.cpp camera_stack_test.cpp
          tsan_suppressions.cpp
  DEPS snbv::dds snbv::config snbv::mapping snbv_dds_types Threads::Threads)
target_include_directories(dds_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
