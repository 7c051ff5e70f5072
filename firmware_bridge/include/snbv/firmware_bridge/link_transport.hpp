#pragma once
/// LinkTransport: how MAVLink 2 frames reach the autopilot, the one seam under AutopilotLink.
/// The link (supervision, stream requests, gating, setpoints) and the MAVLink layer (framing,
/// the stream parser, CRC_EXTRA) are the same over every transport; a transport only moves
/// bytes, plus what its medium says about the autopilot on the side (DroneCAN: NodeStatus
/// uptime and health, ArmingStatus) and what it must say about us (DroneCAN: NodeStatus).
///
/// Implementations: DroneCanTransport (MAVLink in uavcan.tunnel.Targetted over a CanBus),
/// SerialTransport (a UART, termios raw 8N1) and UdpTransport (a UDP socket, mavlink-router
/// style). All are allocation-free after open(), non-blocking, one thread at a time.

#include <cstddef>
#include <cstdint>

#include "snbv/common/clock.hpp"
#include "snbv/common/status.hpp"

namespace snbv {

/// What a transport delivers to the link, from inside poll().
class TransportEvents {
 public:
  virtual ~TransportEvents() = default;
  /// MAVLink bytes received at `stamp` (a stream: a frame may be split over calls, one call
  /// may hold several frames, and garbage is the parser's to skip).
  virtual void onMavlinkBytes(const std::uint8_t* bytes, std::size_t size, TimePoint stamp) noexcept = 0;
  /// The peer's uptime as the medium reports it [s] (DroneCAN NodeStatus).
  virtual void onPeerUptime(std::uint32_t uptime_s) noexcept { (void)uptime_s; }
  /// The peer's arming state as the medium reports it (DroneCAN ArmingStatus).
  virtual void onPeerArmed(bool armed) noexcept { (void)armed; }
  /// The peer's node health (DroneCAN NodeStatus health codes).
  virtual void onPeerHealth(std::uint8_t health) noexcept { (void)health; }
};

/// What the link tells the transport about us once per cycle.
struct LocalReport {
  std::uint32_t uptime_s = 0;
  std::uint8_t health = 0;       ///< NodeStatus health codes (0 OK)
  std::uint16_t link_state = 0;  ///< LinkState, for the medium's status word
};

/// Counters every transport keeps (one meaning each; the medium's own detail is in its
/// own stats, e.g. BusStats).
struct TransportStats {
  std::uint64_t tx_frames = 0;   ///< MAVLink frames handed to the medium
  std::uint64_t tx_dropped = 0;  ///< frames the medium refused or that did not fit (counted, not retried)
  std::uint64_t tx_bytes = 0;
  std::uint64_t rx_bytes = 0;  ///< MAVLink bytes delivered to the link
  std::uint64_t rx_rejected =
      0;                        ///< units refused before the parser (foreign datagram, wrong serial_id, ...)
  std::uint64_t rx_errors = 0;  ///< read errors (the device went away, a socket error)
  std::uint64_t reconnects =
      0;  ///< joined again: emulated bus re-joined a restarted hub, UART reopened, UDP peer re-learnt
  std::size_t tx_high_water = 0;  ///< queued output, in the medium's unit (frames or bytes)
  std::size_t rx_high_water = 0;
};

class LinkTransport {
 public:
  virtual ~LinkTransport() = default;
  /// Sends one complete MAVLink frame now or queues it; never blocks. kResourceExhausted
  /// (counted in tx_dropped) when it cannot be taken; kIoError when the medium is gone.
  [[nodiscard]] virtual Status sendFrame(const std::uint8_t* frame, std::size_t size) noexcept = 0;
  /// Delivers everything received since the last call to `events` and writes out what is
  /// queued. Non-blocking, O(bytes received).
  virtual void poll(TransportEvents& events, TimePoint now) noexcept = 0;
  /// Our status, once per link cycle (DroneCAN: NodeStatus at its rate; the byte streams
  /// have nothing of the kind: the link's MAVLink HEARTBEAT is all the autopilot needs).
  virtual void report(const LocalReport& report, TimePoint now) noexcept {
    (void)report;
    (void)now;
  }
  [[nodiscard]] virtual TransportStats stats() const noexcept = 0;
  /// "dronecan", "serial" or "udp" (for status lines).
  [[nodiscard]] virtual const char* name() const noexcept = 0;
};

}  // namespace snbv
