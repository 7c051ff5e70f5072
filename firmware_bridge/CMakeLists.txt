snbv_module(firmware_bridge
  SOURCES src/config_schema.cpp src/crc.cpp src/can_frame.cpp src/dronecan.cpp src/dronecan_types.cpp
          src/mavlink.cpp src/ned.cpp src/can_bus.cpp src/emulated_bus.cpp src/socketcan.cpp
          src/dronecan_node.cpp src/dronecan_transport.cpp src/serial_transport.cpp src/udp_transport.cpp
          src/autopilot_link.cpp src/candump.cpp src/time_sync.cpp src/pose_history.cpp
  PUBLIC_DEPS snbv::common snbv::config snbv::msgs
  PRIVATE_DEPS Threads::Threads nlohmann_json::nlohmann_json)
snbv_executable(snbv_candump SOURCES app/candump_main.cpp DEPS snbv::firmware_bridge snbv::version)
