snbv_module(sim_hil
  SOURCES src/mission_schema.cpp
  PUBLIC_DEPS snbv::common snbv::config snbv::perception)
snbv_executable(snbv_sil SOURCES app/main.cpp DEPS snbv::sim_hil snbv::service)
