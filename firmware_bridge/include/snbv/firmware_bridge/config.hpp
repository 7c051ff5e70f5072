#pragma once
/// Autopilot link parameters (../shared CAN.md: DroneCAN carrying MAVLink 2 in
/// uavcan.tunnel.Targetted). Plain data; schema in config_schema.hpp.

#include <string>

namespace snbv {

enum class CanTransport { kSocketCan, kEmulated };

struct LinkConfig {
  CanTransport transport = CanTransport::kSocketCan;
  std::string interface = "can0";                  ///< SocketCAN interface
  std::string emulated_bus = "/run/snbv/canbus";   ///< emulated bus hub socket (AF_UNIX)
  int node_id = 42;                                ///< our DroneCAN node id
  int autopilot_node_id = 10;                      ///< the autopilot's DroneCAN node id
  int serial_id = -1;                              ///< tunnel serial_id (-1: any)
  double setpoint_rate_hz = 20.0;                  ///< setpoint stream while in control
  double node_status_rate_hz = 1.0;                ///< our NodeStatus heartbeat
  double autopilot_timeout_s = 0.5;                ///< autopilot silent this long: link down
};

}  // namespace snbv
