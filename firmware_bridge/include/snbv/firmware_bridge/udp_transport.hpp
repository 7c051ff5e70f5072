#pragma once
/// UdpTransport: MAVLink 2 over UDP, the companion's end as mavlink-router and PX4's
/// onboard UDP link expect it: we listen on `bind` (e.g. 0.0.0.0:14540, MAVSDK's and
/// mavlink-router's usual port for the companion) and send to `remote` when it is given;
/// otherwise to the address the first datagram came from (learnt, and learnt again after
/// the peer has been silent for `peer_timeout_s`). Datagrams from any other address are
/// dropped and counted (rx_rejected), as are datagrams longer than the receive buffer.
///
/// Each MAVLink frame goes out as one datagram (the kernel takes it whole or not at all:
/// EAGAIN drops it, counted). Before a peer is known frames are dropped (counted).
/// IPv4 only (dotted quad, no name lookup). Non-blocking, allocation-free after open();
/// one thread at a time.

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "snbv/firmware_bridge/link_transport.hpp"

namespace snbv {

/// Parses "a.b.c.d:port" (port 1-65535; 0 too with `allow_port_zero`: any free port, for a
/// bind address). Address and port in host byte order.
[[nodiscard]] bool parseUdpEndpoint(std::string_view text, std::uint32_t& address, std::uint16_t& port,
                                    bool allow_port_zero = false) noexcept;

struct UdpOptions {
  std::string bind = "0.0.0.0:14540";
  std::string remote;  ///< empty: learn it from the first datagram
  Duration peer_timeout = std::chrono::seconds(3);
};

struct UdpStats {
  std::uint64_t datagrams_rx = 0;
  std::uint64_t datagrams_foreign = 0;    ///< from an address other than the peer (dropped)
  std::uint64_t datagrams_truncated = 0;  ///< longer than the receive buffer (dropped)
  std::uint64_t tx_no_peer = 0;           ///< frames dropped before a peer was known
  std::uint64_t tx_again = 0;             ///< frames dropped because the socket buffer was full
  std::uint64_t peers_learnt = 0;
};

class UdpTransport final : public LinkTransport {
 public:
  static constexpr std::size_t kRxBuffer = 2048;  ///< bytes per datagram (a MAVLink 2 frame is at most 280)
  static constexpr int kMaxDatagramsPerPoll = 64;

  explicit UdpTransport(const UdpOptions& options);
  ~UdpTransport() override;
  UdpTransport(const UdpTransport&) = delete;
  UdpTransport& operator=(const UdpTransport&) = delete;

  /// Creates and binds the socket. kInvalidArgument for an address that does not parse;
  /// kIoError with errno's text when the socket cannot be created or bound.
  [[nodiscard]] Status open() noexcept;
  /// Sets the fixed remote before open() (a peer whose port is known only once it is bound).
  void setRemote(const std::string& remote) { options_.remote = remote; }
  /// The port we are bound to (useful with bind port 0), 0 before open().
  [[nodiscard]] std::uint16_t localPort() const noexcept;
  /// True once the peer is known (configured or learnt).
  [[nodiscard]] bool hasPeer() const noexcept { return has_peer_; }

  [[nodiscard]] Status sendFrame(const std::uint8_t* frame, std::size_t size) noexcept override;
  void poll(TransportEvents& events, TimePoint now) noexcept override;
  [[nodiscard]] TransportStats stats() const noexcept override {
    TransportStats s = stats_;
    s.reconnects = udp_stats_.peers_learnt > 1 ? udp_stats_.peers_learnt - 1 : 0;
    return s;
  }
  [[nodiscard]] const char* name() const noexcept override { return "udp"; }
  [[nodiscard]] const UdpStats& udpStats() const noexcept { return udp_stats_; }

 private:
  UdpOptions options_;
  int fd_ = -1;
  bool fixed_peer_ = false;
  bool has_peer_ = false;
  std::uint32_t peer_address_ = 0;  // host order
  std::uint16_t peer_port_ = 0;
  TimePoint last_peer_rx_{};
  TransportStats stats_{};
  UdpStats udp_stats_{};
};

}  // namespace snbv
