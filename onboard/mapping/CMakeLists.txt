snbv_module(mapping
  SOURCES src/config_schema.cpp
  PUBLIC_DEPS snbv::common snbv::config Eigen3::Eigen)
