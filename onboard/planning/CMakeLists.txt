find_package(ompl REQUIRED)
# OMPL_LIBRARIES also lists Boost's development libraries, which libompl.so already links
# itself; take only libompl (the list's first entry).
list(GET OMPL_LIBRARIES 0 SNBV_OMPL_LIBRARY)

snbv_module(planning
  SOURCES src/config_schema.cpp src/adaptive_strategy.cpp src/trajectory.cpp src/target_list.cpp src/distance_field.cpp
          src/viewpoint_tree.cpp src/clearance_map.cpp src/gain_evaluator.cpp
          src/nbv_planner.cpp src/snbv_policy.cpp src/rhnbv_policy.cpp src/frontier_policy.cpp
          src/planning_volume.cpp
  PUBLIC_DEPS snbv::common snbv::config snbv::perception snbv::msgs snbv::mapping Eigen3::Eigen
  PRIVATE_DEPS ${SNBV_OMPL_LIBRARY})
# OMPL's headers only for the one file that uses them (and as system headers: no warnings).
target_include_directories(snbv_planning SYSTEM PRIVATE ${OMPL_INCLUDE_DIR})
