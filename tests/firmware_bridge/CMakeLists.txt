snbv_test(firmware_bridge_test
  SOURCES dronecan_test.cpp mavlink_test.cpp transport_test.cpp link_test.cpp
  DEPS snbv::firmware_bridge)
