#pragma once
/// Autopilot link parameters (CAN.md: DroneCAN carrying MAVLink 2 in uavcan.tunnel.Targetted;
/// or MAVLink 2 over a UART or UDP). Plain data. Each key is declared once, in the tables
/// below (snbv/config/keys.hpp); the structs and the schema (config_schema.hpp) come from them.

#include <string>

#include "snbv/config/keys.hpp"

namespace snbv {

/// How MAVLink reaches the autopilot: DroneCAN on SocketCAN or the emulated bus, or a byte
/// stream (UART, UDP).
enum class LinkTransportKind { kSocketCan, kEmulated, kSerial, kUdp };
/// Whose rules the link follows: ArduPilot GUIDED or PX4 OFFBOARD (firmware_bridge/README.md).
enum class AutopilotKind { kArduPilot, kPx4 };

/// link.serial: MAVLink over a UART (to the autopilot's TELEM2).
#define SNBV_SERIAL_LINK_KEYS(KEY, CHOICE, SECTION)                                                       \
  KEY(std::string, device, "/dev/ttyTHS1", .items(1, 255), "The companion's UART device wired to TELEM2") \
  KEY(int, baud, 921600, .range(9600, 3000000),                                                           \
      "Baud, 8N1, no flow control: the autopilot's SERIALn_BAUD (ArduPilot) or SER_TEL2_BAUD (PX4)")      \
  KEY(int, tx_buffer_bytes, 4096, .range(512, 65536),                                                     \
      "Output ring; a frame that does not fit is dropped and counted")

struct SerialLinkConfig {
  SNBV_CONFIG_MEMBERS(SNBV_SERIAL_LINK_KEYS)
};

/// link.udp: MAVLink over UDP (mavlink-router, PX4's onboard UDP link).
#define SNBV_UDP_LINK_KEYS(KEY, CHOICE, SECTION)                                                        \
  KEY(std::string, bind, "0.0.0.0:14540", .items(9, 21),                                                \
      "Local IPv4 address:port we listen on (PX4/MAVSDK: 14540)")                                       \
  KEY(std::string, remote, "", .items(0, 21),                                                           \
      "The autopilot's (or mavlink-router's) IPv4 address:port; empty: learnt from its first datagram") \
  KEY(double, peer_timeout_s, 3.0, .range(0.5, 60.0).unit("s"),                                         \
      "A learnt peer silent this long is forgotten and learnt again from the next datagram")

struct UdpLinkConfig {
  SNBV_CONFIG_MEMBERS(SNBV_UDP_LINK_KEYS)
};

/// link: the autopilot link.
#define SNBV_LINK_KEYS(KEY, CHOICE, SECTION)                                                                \
  CHOICE(                                                                                                   \
      LinkTransportKind, transport, LinkTransportKind::kSocketCan,                                          \
      ({{"socketcan", LinkTransportKind::kSocketCan},                                                       \
        {"emulated", LinkTransportKind::kEmulated},                                                         \
        {"serial", LinkTransportKind::kSerial},                                                             \
        {"udp", LinkTransportKind::kUdp}}),                                                                 \
      "SocketCAN on the vehicle; the emulated CAN bus where the kernel has no AF_CAN; MAVLink over a UART " \
      "(link.serial) or UDP (link.udp)")                                                                    \
  CHOICE(AutopilotKind, autopilot, AutopilotKind::kArduPilot,                                               \
         ({{"ardupilot", AutopilotKind::kArduPilot}, {"px4", AutopilotKind::kPx4}}),                        \
         "ArduPilot: setpoints only armed in GUIDED (guided_mode); PX4: a setpoint stream whenever in "     \
         "contact, "                                                                                        \
         "setpoints acted on armed in OFFBOARD (main mode 6)")                                              \
  SECTION(SerialLinkConfig, serial, {}, serialSchema())                                                     \
  SECTION(UdpLinkConfig, udp, {}, udpSchema())                                                              \
  KEY(std::string, interface, "can0", .items(1, 15), "SocketCAN interface name")                            \
  KEY(std::string, emulated_bus, "/run/snbv/canbus", .items(1, 107),                                        \
      "Emulated bus hub socket path (AF_UNIX)")                                                             \
  KEY(int, node_id, 42, .range(1, 127), "Our DroneCAN node id")                                             \
  KEY(int, autopilot_node_id, 10, .range(1, 127), "The autopilot's DroneCAN node id")                       \
  KEY(int, serial_id, 0, .range(0, 15),                                                                     \
      "uavcan.tunnel.Targetted serial_id we send on and accept: the autopilot's CAN_D1_UC_S1_IDX (int5 "    \
      "field)")                                                                                             \
  KEY(double, setpoint_rate_hz, 20.0, .range(5.0, 100.0).unit("Hz"),                                        \
      "Setpoint stream rate while in control (never below 5 Hz)")                                           \
  KEY(double, node_status_rate_hz, 1.0, .range(1.0, 10.0).unit("Hz"), "Our NodeStatus heartbeat rate")      \
  KEY(double, autopilot_timeout_s, 0.5, .range(0.1, 5.0).unit("s"),                                         \
      "A requested stream (LOCAL_POSITION_NED, ATTITUDE_QUATERNION) silent this long: link down, no new "   \
      "goals")                                                                                              \
  KEY(double, heartbeat_timeout_s, 3.0, .range(1.0, 10.0).unit("s"),                                        \
      "No autopilot HEARTBEAT (1 Hz) this long: link down")                                                 \
  KEY(double, stream_rate_hz, 20.0, .range(5.0, 100.0).unit("Hz"),                                          \
      "Rate requested with MAV_CMD_SET_MESSAGE_INTERVAL for LOCAL_POSITION_NED and ATTITUDE_QUATERNION")    \
  KEY(double, heartbeat_request_hz, 5.0, .range(0.0, 10.0).unit("Hz"),                                      \
      "HEARTBEAT rate requested from the autopilot: its mode (GUIDED or not) is seen within one period; 0 " \
      "leaves its 1 Hz")                                                                                    \
  KEY(double, timesync_rate_hz, 2.0, .range(0.0, 20.0).unit("Hz"),                                          \
      "TIMESYNC requests to the autopilot; its answers map the autopilot's clock (time_boot_ms) to ours, "  \
      "so "                                                                                                 \
      "camera frames are posed from its LOCAL_POSITION_NED/ATTITUDE_QUATERNION; 0: none")                   \
  KEY(double, command_retry_s, 0.5, .range(0.05, 5.0).unit("s"),                                            \
      "A stream request not acknowledged (or refused) within this is sent again")                           \
  KEY(int, guided_mode, 4, .range(0, 255),                                                                  \
      "HEARTBEAT custom_mode in which the autopilot takes our setpoints (ArduCopter GUIDED: 4)")            \
  KEY(double, statustext_min_interval_s, 1.0, .range(0.1, 60.0).unit("s"),                                  \
      "Our STATUSTEXT to the ground station: at most one per this interval (the rest counted)")             \
  KEY(double, heartbeat_rate_hz, 2.0, .range(1.0, 10.0).unit("Hz"),                                         \
      "Our MAVLink HEARTBEAT rate inside the tunnel (the autopilot's companion watchdog)")                  \
  KEY(int, mavlink_sysid, 1, .range(1, 255), "Our MAVLink system id (the vehicle's)")                       \
  KEY(int, mavlink_compid, 191, .range(1, 255), "Our MAVLink component id (191: onboard computer)")         \
  KEY(int, autopilot_sysid, 1, .range(1, 255), "The autopilot's MAVLink system id")                         \
  KEY(int, autopilot_compid, 1, .range(1, 255), "The autopilot's MAVLink component id")                     \
  KEY(bool, can_fd, false, , "Open the CAN socket for CAN FD frames")                                       \
  KEY(double, tx_retry_timeout_s, 0.010, .range(0.0, 0.1).unit("s"),                                        \
      "A frame refused with ENOBUFS is retried this long, then dropped and counted")                        \
  KEY(int, tx_ring_frames, 256, .range(16, 4096), "TX ring capacity in frames")                             \
  KEY(int, rx_ring_frames, 256, .range(16, 4096), "RX ring capacity in frames")

struct LinkConfig {
  SNBV_CONFIG_MEMBERS(SNBV_LINK_KEYS)
};

}  // namespace snbv
