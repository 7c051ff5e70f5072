# The emulated autopilot: ArduPilot-GUIDED-like, on the very frames of firmware_bridge.
snbv_module(sim_autopilot
  SOURCES src/emulated_autopilot.cpp
  PUBLIC_DEPS snbv::firmware_bridge snbv::msgs snbv::common)
