# The emulated autopilot: ArduPilot-GUIDED-like, on the very frames of firmware_bridge,
# flying the SIL dynamics (DynamicsPort) behind the real link (CanLinkedVehicle).
snbv_module(sim_autopilot
  SOURCES src/emulated_autopilot.cpp src/dynamics_port.cpp src/can_linked_vehicle.cpp
  PUBLIC_DEPS snbv::sim_hil snbv::firmware_bridge snbv::msgs snbv::common)
