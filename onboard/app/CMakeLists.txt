snbv_executable(snbv_onboard SOURCES main.cpp dds_bridge.cpp DEPS snbv::service snbv::dds snbv::version)
