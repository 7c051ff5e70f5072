# The whole onboard configuration (the service's and the DDS edge's) and its files: the
# service library itself knows nothing of DDS.
snbv_module(onboard_config
  SOURCES src/onboard_config.cpp
  PUBLIC_DEPS snbv::service snbv::dds snbv::config)
snbv_executable(snbv_onboard SOURCES main.cpp dds_bridge.cpp DEPS snbv::onboard_config snbv::version)
