snbv_test(sim_hil_test
  SOURCES scene_test.cpp camera_test.cpp dynamics_test.cpp lockstep_test.cpp
  DEPS snbv::sim_hil snbv::config)
target_compile_definitions(sim_hil_test PRIVATE SNBV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

snbv_benchmark(snbv_sim_benchmark SOURCES camera_benchmark.cpp DEPS snbv::sim_hil)
if(TARGET snbv_sim_benchmark)
  target_compile_definitions(snbv_sim_benchmark PRIVATE SNBV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()

# The SIL dynamics flown by the emulated autopilot through the real CAN link.
if(TARGET snbv_sim_autopilot)
  snbv_test(sim_linked_test SOURCES can_linked_vehicle_test.cpp DEPS snbv::sim_autopilot snbv::sim_hil)
  target_compile_definitions(sim_linked_test PRIVATE SNBV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
