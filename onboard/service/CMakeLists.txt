snbv_module(service
  SOURCES src/config_schema.cpp
  PUBLIC_DEPS snbv::common snbv::config snbv::perception snbv::mapping snbv::planning
              snbv::firmware_bridge)
