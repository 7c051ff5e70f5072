snbv_module(firmware_bridge
  SOURCES src/config_schema.cpp
  PUBLIC_DEPS snbv::common snbv::config)
