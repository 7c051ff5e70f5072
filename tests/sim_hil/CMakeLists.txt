snbv_test(sim_hil_test
  SOURCES scene_test.cpp camera_test.cpp dynamics_test.cpp lockstep_test.cpp
  DEPS snbv::sim_hil snbv::config)
target_compile_definitions(sim_hil_test PRIVATE SNBV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

snbv_benchmark(snbv_sim_benchmark SOURCES camera_benchmark.cpp DEPS snbv::sim_hil)
if(TARGET snbv_sim_benchmark)
  target_compile_definitions(snbv_sim_benchmark PRIVATE SNBV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()

snbv_test(sim_mission_test SOURCES mission_test.cpp DEPS snbv::sim_mission snbv::config)
target_compile_definitions(sim_mission_test PRIVATE SNBV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
