#include "snbv/firmware_bridge/config_schema.hpp"

#include <cstdint>

#include "snbv/firmware_bridge/serial_transport.hpp"
#include "snbv/firmware_bridge/udp_transport.hpp"

namespace snbv {
namespace {

const config::TypedSection<SerialLinkConfig>& serialSchema() {
  static const auto schema = [] {
    config::TypedSection<SerialLinkConfig> s("serial", "UART settings (transport: serial)");
    SNBV_CONFIG_ENTRIES(s, SNBV_SERIAL_LINK_KEYS);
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
    config::TypedSection<UdpLinkConfig> s("udp", "UDP settings (transport: udp)");
    SNBV_CONFIG_ENTRIES(s, SNBV_UDP_LINK_KEYS);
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
    SNBV_CONFIG_ENTRIES(s, SNBV_LINK_KEYS);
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
