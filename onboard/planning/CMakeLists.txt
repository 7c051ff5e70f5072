snbv_module(planning
  SOURCES src/config_schema.cpp src/adaptive_strategy.cpp src/trajectory.cpp src/target_list.cpp
  PUBLIC_DEPS snbv::common snbv::config snbv::perception snbv::msgs Eigen3::Eigen)
