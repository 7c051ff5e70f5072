snbv_test(planning_test
  SOURCES gain_test.cpp adaptive_strategy_test.cpp trajectory_test.cpp target_list_test.cpp viewpoint_tree_test.cpp gain_evaluator_test.cpp nbv_planner_test.cpp
  DEPS snbv::planning)

if(SNBV_BUILD_BENCHMARKS)
  add_executable(planning_benchmark planning_benchmark.cpp)
  target_link_libraries(planning_benchmark PRIVATE snbv_warnings snbv::planning snbv::mapping snbv_mapping_testsupport)
endif()
