snbv_module(sim_hil
  SOURCES src/mission_schema.cpp
  PUBLIC_DEPS snbv::common snbv::config snbv::perception)
snbv_executable(snbv_sil SOURCES app/main.cpp DEPS snbv::sim_hil snbv::service)

# The emulated autopilot (speaks the CAN protocol of firmware_bridge to the SIL vehicle).
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/autopilot/CMakeLists.txt)
  add_subdirectory(autopilot)
endif()
