snbv_module(planning
  SOURCES src/config_schema.cpp
  PUBLIC_DEPS snbv::common snbv::config)
