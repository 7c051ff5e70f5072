snbv_test(planning_test
  SOURCES gain_test.cpp clearance_map_test.cpp adaptive_strategy_test.cpp trajectory_test.cpp target_list_test.cpp viewpoint_tree_test.cpp gain_evaluator_test.cpp nbv_planner_test.cpp
          policy_split_test.cpp heading_choice_test.cpp
  DEPS snbv::planning)
target_compile_definitions(planning_test PRIVATE SNBV_PLANNING_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")

if(SNBV_BUILD_BENCHMARKS AND SNBV_BUILD_SIL)
  # Plans on mid-mission maps recorded by flying the shipped SIL missions (so it links the
  # mission runner); the maps are cached beside the binary.
  add_executable(planning_benchmark planning_benchmark.cpp)
  target_link_libraries(planning_benchmark PRIVATE snbv_warnings snbv::planning snbv::mapping snbv::sim_mission
                        snbv::onboard_config snbv::config snbv::version)
  target_compile_definitions(planning_benchmark PRIVATE SNBV_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                             SNBV_BENCH_MAP_DIR="${CMAKE_CURRENT_BINARY_DIR}/planning_maps")
endif()
