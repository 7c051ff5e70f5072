snbv_test(sim_hil_test
  SOURCES scene_test.cpp
  DEPS snbv::sim_hil snbv::config)
target_compile_definitions(sim_hil_test PRIVATE SNBV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
