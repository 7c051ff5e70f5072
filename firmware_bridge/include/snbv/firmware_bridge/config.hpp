#pragma once
/// Autopilot link parameters (CAN.md: DroneCAN carrying MAVLink 2 in uavcan.tunnel.Targetted;
/// or MAVLink 2 over a UART or UDP). Plain data; schema in config_schema.hpp.

#include <string>

namespace snbv {

/// How MAVLink reaches the autopilot: DroneCAN on SocketCAN or the emulated bus, or a byte
/// stream (UART, UDP).
enum class LinkTransportKind { kSocketCan, kEmulated, kSerial, kUdp };
/// Whose rules the link follows: ArduPilot GUIDED or PX4 OFFBOARD (firmware_bridge/README.md).
enum class AutopilotKind { kArduPilot, kPx4 };

/// MAVLink over a UART (to the autopilot's TELEM2).
struct SerialLinkConfig {
  std::string device = "/dev/ttyTHS1";  ///< the companion's UART
  int baud = 921600;                    ///< = the autopilot's SERIALn_BAUD / SER_TEL2_BAUD
  int tx_buffer_bytes = 4096;           ///< output ring [bytes]
};

/// MAVLink over UDP (mavlink-router, PX4's onboard UDP link).
struct UdpLinkConfig {
  std::string bind = "0.0.0.0:14540";  ///< where we listen
  std::string remote;                  ///< where the autopilot listens; empty: learnt from its first datagram
  double peer_timeout_s = 3.0;         ///< a learnt peer silent this long is learnt again
};

struct LinkConfig {
  LinkTransportKind transport = LinkTransportKind::kSocketCan;
  AutopilotKind autopilot = AutopilotKind::kArduPilot;
  SerialLinkConfig serial;
  UdpLinkConfig udp;
  std::string interface = "can0";                 ///< SocketCAN interface
  std::string emulated_bus = "/run/snbv/canbus";  ///< emulated bus hub socket (AF_UNIX)
  int node_id = 42;                               ///< our DroneCAN node id
  int autopilot_node_id = 10;                     ///< the autopilot's DroneCAN node id
  int serial_id = 0;                              ///< tunnel serial_id = CAN_D1_UC_S1_IDX (0-15)
  double setpoint_rate_hz = 20.0;                 ///< setpoint stream while in control
  double node_status_rate_hz = 1.0;               ///< our NodeStatus heartbeat
  double autopilot_timeout_s = 0.5;               ///< a requested stream silent this long: link down
  double heartbeat_timeout_s = 3.0;               ///< no autopilot HEARTBEAT this long: link down
  double stream_rate_hz = 20.0;                   ///< LOCAL_POSITION_NED + ATTITUDE_QUATERNION, requested
  double heartbeat_request_hz = 5.0;              ///< autopilot HEARTBEAT rate requested (0: its 1 Hz)
  double timesync_rate_hz = 2.0;           ///< TIMESYNC requests (the autopilot's clock on ours); 0: none
  double command_retry_s = 0.5;            ///< un-acked stream request: sent again after
  int guided_mode = 4;                     ///< custom_mode taking setpoints (Copter GUIDED)
  double statustext_min_interval_s = 1.0;  ///< at most one STATUSTEXT of ours per this interval
  double heartbeat_rate_hz = 2.0;          ///< our MAVLink HEARTBEAT in the tunnel
  int mavlink_sysid = 1;                   ///< our MAVLink system id (the vehicle's)
  int mavlink_compid = 191;                ///< our MAVLink component (onboard computer)
  int autopilot_sysid = 1;                 ///< the autopilot's MAVLink system id
  int autopilot_compid = 1;                ///< the autopilot's MAVLink component id
  bool can_fd = false;                     ///< open the bus for CAN FD frames
  double tx_retry_timeout_s = 0.010;       ///< ENOBUFS: retry a frame this long, then drop it
  int tx_ring_frames = 256;                ///< TX ring capacity [frames]
  int rx_ring_frames = 256;                ///< RX ring capacity [frames]
};

}  // namespace snbv
