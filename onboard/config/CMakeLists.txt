# The config loader is the only code that sees YAML: yaml-cpp is a PRIVATE dependency.
snbv_module(config
  SOURCES src/schema.cpp src/loader.cpp
  PUBLIC_DEPS snbv::common
  PRIVATE_DEPS yaml-cpp)
