#include "snbv/firmware_bridge/udp_transport.hpp"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cstring>

namespace snbv {
namespace {

sockaddr_in socketAddress(std::uint32_t address, std::uint16_t port) noexcept {
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(address);
  a.sin_port = htons(port);
  return a;
}

}  // namespace

bool parseUdpEndpoint(std::string_view text, std::uint32_t& address, std::uint16_t& port,
                      bool allow_port_zero) noexcept {
  const std::size_t colon = text.rfind(':');
  if (colon == std::string_view::npos || colon == 0 || colon + 1 >= text.size() || colon > 15) return false;
  char host[16] = {};
  std::memcpy(host, text.data(), colon);
  in_addr a{};
  if (::inet_pton(AF_INET, host, &a) != 1) return false;
  unsigned value = 0;
  const char* first = text.data() + colon + 1;
  const char* last = text.data() + text.size();
  const auto r = std::from_chars(first, last, value);
  if (r.ec != std::errc{} || r.ptr != last || (value == 0 && !allow_port_zero) || value > 65535) return false;
  address = ntohl(a.s_addr);
  port = static_cast<std::uint16_t>(value);
  return true;
}

UdpTransport::UdpTransport(const UdpOptions& options) : options_(options) {}

UdpTransport::~UdpTransport() {
  if (fd_ >= 0) ::close(fd_);
}

Status UdpTransport::open() noexcept {
  std::uint32_t bind_address = 0;
  std::uint16_t bind_port = 0;
  // Port 0 (any free port) is allowed for the bind address, for tests.
  if (!parseUdpEndpoint(options_.bind, bind_address, bind_port, true)) {
    return {StatusCode::kInvalidArgument, "udp: bind address is not a.b.c.d:port"};
  }
  if (!options_.remote.empty()) {
    if (!parseUdpEndpoint(options_.remote, peer_address_, peer_port_)) {
      return {StatusCode::kInvalidArgument, "udp: remote address is not a.b.c.d:port"};
    }
    fixed_peer_ = has_peer_ = true;
  }
  const int fd = ::socket(AF_INET, SOCK_DGRAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
  if (fd < 0) return {StatusCode::kIoError, std::strerror(errno)};
  const sockaddr_in a = socketAddress(bind_address, bind_port);
  if (::bind(fd, reinterpret_cast<const sockaddr*>(&a), sizeof a) != 0) {
    const int e = errno;
    ::close(fd);
    return {StatusCode::kIoError, std::strerror(e)};
  }
  fd_ = fd;
  return Status::ok();
}

std::uint16_t UdpTransport::localPort() const noexcept {
  if (fd_ < 0) return 0;
  sockaddr_in a{};
  socklen_t len = sizeof a;
  if (::getsockname(fd_, reinterpret_cast<sockaddr*>(&a), &len) != 0) return 0;
  return ntohs(a.sin_port);
}

Status UdpTransport::sendFrame(const std::uint8_t* frame, std::size_t size) noexcept {
  if (fd_ < 0) return {StatusCode::kIoError, "udp: socket not open"};
  if (!has_peer_) {
    ++udp_stats_.tx_no_peer;
    ++stats_.tx_dropped;
    return {StatusCode::kUnavailable, "udp: no peer yet"};
  }
  const sockaddr_in to = socketAddress(peer_address_, peer_port_);
  const ssize_t n =
      ::sendto(fd_, frame, size, MSG_DONTWAIT, reinterpret_cast<const sockaddr*>(&to), sizeof to);
  if (n == static_cast<ssize_t>(size)) {
    ++stats_.tx_frames;
    stats_.tx_bytes += size;
    return Status::ok();
  }
  ++stats_.tx_dropped;
  if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK || errno == ENOBUFS)) {
    ++udp_stats_.tx_again;
    return {StatusCode::kResourceExhausted, "udp: socket buffer full"};
  }
  return {StatusCode::kIoError, "udp: send failed"};
}

void UdpTransport::poll(TransportEvents& events, TimePoint now) noexcept {
  if (fd_ < 0) return;
  if (!fixed_peer_ && has_peer_ && now - last_peer_rx_ >= options_.peer_timeout) {
    has_peer_ = false;  // the autopilot (or the router) may come back from another port
  }
  std::uint8_t buf[kRxBuffer];
  for (int i = 0; i < kMaxDatagramsPerPoll; ++i) {
    sockaddr_in from{};
    socklen_t len = sizeof from;
    const ssize_t n =
        ::recvfrom(fd_, buf, sizeof buf, MSG_DONTWAIT | MSG_TRUNC, reinterpret_cast<sockaddr*>(&from), &len);
    if (n < 0) {
      if (errno != EAGAIN && errno != EWOULDBLOCK && errno != EINTR) ++stats_.rx_errors;
      return;
    }
    ++udp_stats_.datagrams_rx;
    const std::uint32_t address = ntohl(from.sin_addr.s_addr);
    const std::uint16_t port = ntohs(from.sin_port);
    if (!has_peer_) {
      has_peer_ = true;
      peer_address_ = address;
      peer_port_ = port;
      ++udp_stats_.peers_learnt;
    } else if (address != peer_address_ || port != peer_port_) {
      ++udp_stats_.datagrams_foreign;
      ++stats_.rx_rejected;
      continue;
    }
    if (static_cast<std::size_t>(n) > sizeof buf) {
      ++udp_stats_.datagrams_truncated;
      ++stats_.rx_rejected;
      continue;
    }
    last_peer_rx_ = now;
    const auto got = static_cast<std::size_t>(n);
    stats_.rx_bytes += got;
    stats_.rx_high_water = std::max(stats_.rx_high_water, got);
    events.onMavlinkBytes(buf, got, now);
  }
}

}  // namespace snbv
