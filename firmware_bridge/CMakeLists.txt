snbv_module(firmware_bridge
  SOURCES src/config_schema.cpp src/crc.cpp src/can_frame.cpp src/dronecan.cpp src/dronecan_types.cpp
          src/mavlink.cpp src/ned.cpp
  PUBLIC_DEPS snbv::common snbv::config snbv::msgs)
