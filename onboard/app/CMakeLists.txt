snbv_executable(snbv_onboard SOURCES main.cpp DEPS snbv::service)
