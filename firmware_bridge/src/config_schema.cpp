#include "snbv/firmware_bridge/config_schema.hpp"

#include <cstdint>

#include "snbv/firmware_bridge/serial_transport.hpp"
#include "snbv/firmware_bridge/udp_transport.hpp"

namespace snbv {
namespace {

const config::TypedSection<SerialLinkConfig>& serialSchema() {
  static const auto schema = [] {
    config::TypedSection<SerialLinkConfig> s("serial", "MAVLink 2 over a UART (transport: serial)");
    s.add("device", &SerialLinkConfig::device)
        .items(1, 255)
        .doc("The companion's UART device wired to TELEM2");
    s.add("baud", &SerialLinkConfig::baud)
        .range(9600, 3000000)
        .doc("Baud, 8N1, no flow control: the autopilot's SERIALn_BAUD (ArduPilot) or SER_TEL2_BAUD (PX4)");
    s.add("tx_buffer_bytes", &SerialLinkConfig::tx_buffer_bytes)
        .range(512, 65536)
        .doc("Output ring; a frame that does not fit is dropped and counted");
    s.addCheck("baud",
               "a baud termios can set (9600 19200 38400 57600 115200 230400 460800 500000 576000 921600 "
               "1000000 1500000 2000000 3000000)",
               [](const SerialLinkConfig& c) {
                 return SerialTransport::supportedBaud(c.baud) ? std::string()
                                                               : std::string("not a standard baud");
               });
    return s;
  }();
  return schema;
}

std::string endpointError(const std::string& text, bool allow_port_zero) {
  std::uint32_t address = 0;
  std::uint16_t port = 0;
  return parseUdpEndpoint(text, address, port, allow_port_zero) ? std::string()
                                                                : "'" + text + "' is not a.b.c.d:port";
}

const config::TypedSection<UdpLinkConfig>& udpSchema() {
  static const auto schema = [] {
    config::TypedSection<UdpLinkConfig> s("udp", "MAVLink 2 over UDP (transport: udp)");
    s.add("bind", &UdpLinkConfig::bind)
        .items(9, 21)
        .doc("Local IPv4 address:port we listen on (PX4/MAVSDK: 14540)");
    s.add("remote", &UdpLinkConfig::remote)
        .items(0, 21)
        .doc(
            "The autopilot's (or mavlink-router's) IPv4 address:port; empty: learnt from its first datagram");
    s.add("peer_timeout_s", &UdpLinkConfig::peer_timeout_s)
        .range(0.5, 60.0)
        .unit("s")
        .doc("A learnt peer silent this long is forgotten and learnt again from the next datagram");
    s.addCheck("bind", "an IPv4 address:port",
               [](const UdpLinkConfig& c) { return endpointError(c.bind, true); });
    s.addCheck("remote", "empty or an IPv4 address:port", [](const UdpLinkConfig& c) {
      return c.remote.empty() ? std::string() : endpointError(c.remote, false);
    });
    return s;
  }();
  return schema;
}

}  // namespace

const config::TypedSection<LinkConfig>& linkSchema() {
  static const auto schema = [] {
    config::TypedSection<LinkConfig> s("link",
                                       "Autopilot link: DroneCAN + MAVLink 2, or MAVLink 2 over UART/UDP");
    s.addChoice("transport", &LinkConfig::transport,
                {{"socketcan", LinkTransportKind::kSocketCan},
                 {"emulated", LinkTransportKind::kEmulated},
                 {"serial", LinkTransportKind::kSerial},
                 {"udp", LinkTransportKind::kUdp}})
        .doc(
            "SocketCAN on the vehicle; the emulated CAN bus where the kernel has no AF_CAN; MAVLink over a "
            "UART "
            "(link.serial) or UDP (link.udp)");
    s.addChoice("autopilot", &LinkConfig::autopilot,
                {{"ardupilot", AutopilotKind::kArduPilot}, {"px4", AutopilotKind::kPx4}})
        .doc(
            "ArduPilot: setpoints only armed in GUIDED (guided_mode); PX4: a setpoint stream whenever in "
            "contact, "
            "setpoints acted on armed in OFFBOARD (main mode 6)");
    s.addSection("serial", &LinkConfig::serial, serialSchema()).doc("UART settings (transport: serial)");
    s.addSection("udp", &LinkConfig::udp, udpSchema()).doc("UDP settings (transport: udp)");
    s.add("interface", &LinkConfig::interface).items(1, 15).doc("SocketCAN interface name");
    s.add("emulated_bus", &LinkConfig::emulated_bus).items(1, 107).doc("Emulated bus hub socket path");
    s.add("node_id", &LinkConfig::node_id).range(1, 127).doc("Our DroneCAN node id");
    s.add("autopilot_node_id", &LinkConfig::autopilot_node_id)
        .range(1, 127)
        .doc("The autopilot's DroneCAN node id");
    s.add("serial_id", &LinkConfig::serial_id)
        .range(0, 15)
        .doc(
            "uavcan.tunnel.Targetted serial_id we send on and accept: the autopilot's CAN_D1_UC_S1_IDX (int5 "
            "field)");
    s.add("setpoint_rate_hz", &LinkConfig::setpoint_rate_hz)
        .range(5.0, 100.0)
        .unit("Hz")
        .doc("Setpoint stream rate while in control (never below 5 Hz)");
    s.add("node_status_rate_hz", &LinkConfig::node_status_rate_hz)
        .range(1.0, 10.0)
        .unit("Hz")
        .doc("Our NodeStatus heartbeat rate");
    s.add("autopilot_timeout_s", &LinkConfig::autopilot_timeout_s)
        .range(0.1, 5.0)
        .unit("s")
        .doc(
            "A requested stream (LOCAL_POSITION_NED, ATTITUDE_QUATERNION) silent this long: link down, no "
            "new goals");
    s.add("heartbeat_timeout_s", &LinkConfig::heartbeat_timeout_s)
        .range(1.0, 10.0)
        .unit("s")
        .doc("No autopilot HEARTBEAT (1 Hz) this long: link down");
    s.add("stream_rate_hz", &LinkConfig::stream_rate_hz)
        .range(5.0, 100.0)
        .unit("Hz")
        .doc(
            "Rate requested with MAV_CMD_SET_MESSAGE_INTERVAL for LOCAL_POSITION_NED and "
            "ATTITUDE_QUATERNION");
    s.add("heartbeat_request_hz", &LinkConfig::heartbeat_request_hz)
        .range(0.0, 10.0)
        .unit("Hz")
        .doc(
            "HEARTBEAT rate requested from the autopilot: its mode (GUIDED or not) is seen within one "
            "period; 0 leaves its 1 Hz");
    s.add("timesync_rate_hz", &LinkConfig::timesync_rate_hz)
        .range(0.0, 20.0)
        .unit("Hz")
        .doc(
            "TIMESYNC requests to the autopilot; its answers map the autopilot's clock (time_boot_ms) to "
            "ours, so camera frames are posed from its LOCAL_POSITION_NED/ATTITUDE_QUATERNION; 0: none");
    s.add("command_retry_s", &LinkConfig::command_retry_s)
        .range(0.05, 5.0)
        .unit("s")
        .doc("A stream request not acknowledged (or refused) within this is sent again");
    s.add("guided_mode", &LinkConfig::guided_mode)
        .range(0, 255)
        .doc("HEARTBEAT custom_mode in which the autopilot takes our setpoints (ArduCopter GUIDED: 4)");
    s.add("statustext_min_interval_s", &LinkConfig::statustext_min_interval_s)
        .range(0.1, 60.0)
        .unit("s")
        .doc("Our STATUSTEXT to the ground station: at most one per this interval (the rest counted)");
    s.add("heartbeat_rate_hz", &LinkConfig::heartbeat_rate_hz)
        .range(1.0, 10.0)
        .unit("Hz")
        .doc("Our MAVLink HEARTBEAT rate inside the tunnel (the autopilot's companion watchdog)");
    s.add("mavlink_sysid", &LinkConfig::mavlink_sysid).range(1, 255).doc("Our MAVLink system id");
    s.add("mavlink_compid", &LinkConfig::mavlink_compid)
        .range(1, 255)
        .doc("Our MAVLink component id (191: onboard computer)");
    s.add("autopilot_sysid", &LinkConfig::autopilot_sysid)
        .range(1, 255)
        .doc("The autopilot's MAVLink system id");
    s.add("autopilot_compid", &LinkConfig::autopilot_compid)
        .range(1, 255)
        .doc("The autopilot's MAVLink component id");
    s.add("can_fd", &LinkConfig::can_fd).doc("Open the CAN socket for CAN FD frames");
    s.add("tx_retry_timeout_s", &LinkConfig::tx_retry_timeout_s)
        .range(0.0, 0.1)
        .unit("s")
        .doc("A frame refused with ENOBUFS is retried this long, then dropped and counted");
    s.add("tx_ring_frames", &LinkConfig::tx_ring_frames).range(16, 4096).doc("TX ring capacity in frames");
    s.add("rx_ring_frames", &LinkConfig::rx_ring_frames).range(16, 4096).doc("RX ring capacity in frames");
    s.addCheck("heartbeat_timeout_s", "at least autopilot_timeout_s", [](const LinkConfig& c) {
      return c.heartbeat_timeout_s >= c.autopilot_timeout_s
                 ? std::string()
                 : std::string("the heartbeat timeout cannot be shorter than the stream timeout");
    });
    s.addCheck("autopilot", "px4 only over serial or udp", [](const LinkConfig& c) {
      const bool can =
          c.transport == LinkTransportKind::kSocketCan || c.transport == LinkTransportKind::kEmulated;
      return c.autopilot == AutopilotKind::kPx4 && can
                 ? std::string("PX4 takes no companion setpoints over DroneCAN: use transport serial or udp")
                 : std::string();
    });
    s.addCheck("autopilot_node_id", "a node id other than node_id", [](const LinkConfig& c) {
      return c.node_id != c.autopilot_node_id ? std::string()
                                              : std::string("the autopilot cannot share our node id");
    });
    return s;
  }();
  return schema;
}

}  // namespace snbv
