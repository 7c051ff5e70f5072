#include "snbv/firmware_bridge/config_schema.hpp"

namespace snbv {

const config::TypedSection<LinkConfig>& linkSchema() {
  static const auto schema = [] {
    config::TypedSection<LinkConfig> s("link", "Autopilot link over CAN (DroneCAN + MAVLink 2)");
    s.addChoice("transport", &LinkConfig::transport,
                {{"socketcan", CanTransport::kSocketCan}, {"emulated", CanTransport::kEmulated}})
        .doc("SocketCAN on the vehicle; the emulated bus where the kernel has no AF_CAN");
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
    s.addCheck("autopilot_node_id", "a node id other than node_id", [](const LinkConfig& c) {
      return c.node_id != c.autopilot_node_id ? std::string()
                                              : std::string("the autopilot cannot share our node id");
    });
    return s;
  }();
  return schema;
}

}  // namespace snbv
