#include "snbv/firmware_bridge/emulated_bus.hpp"

#include <poll.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/un.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstddef>
#include <cstring>

namespace snbv {
namespace {

bool makeAddress(const std::string& path, sockaddr_un& addr, socklen_t& len) noexcept {
  if (path.empty() || path.size() >= sizeof(addr.sun_path)) return false;
  std::memset(&addr, 0, sizeof addr);
  addr.sun_family = AF_UNIX;
  std::memcpy(addr.sun_path, path.c_str(), path.size() + 1);
  len = static_cast<socklen_t>(offsetof(sockaddr_un, sun_path) + path.size() + 1);
  return true;
}

/// True when a socket is bound and alive at `path`: a datagram connect succeeds, or is
/// refused with EPERM because that socket is connected to another peer (a port joined to
/// its hub). A socket file left by a dead process gives ECONNREFUSED.
bool liveSocketAt(const std::string& path) noexcept {
  sockaddr_un addr;
  socklen_t len = 0;
  if (!makeAddress(path, addr, len)) return false;
  const int fd = ::socket(AF_UNIX, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  if (fd < 0) return false;
  const bool live = ::connect(fd, reinterpret_cast<const sockaddr*>(&addr), len) == 0 || errno == EPERM;
  ::close(fd);
  return live;
}

/// Identity of the file at `path` (inode and change time: a freed inode number may be
/// given to the next socket at once), 0 when there is none.
std::uint64_t inodeAt(const std::string& path) noexcept {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) return 0;
  const auto ctime_ns = static_cast<std::uint64_t>(st.st_ctim.tv_sec) * 1000000000u +
                        static_cast<std::uint64_t>(st.st_ctim.tv_nsec);
  return (static_cast<std::uint64_t>(st.st_ino) * 0x9E3779B97F4A7C15ull) ^ ctime_ns;
}

/// The hub's socket is gone (closed, or replaced by a restarted hub's).
bool hubGone(int e) noexcept {
  return e == ECONNREFUSED || e == ENOTCONN || e == ENOENT || e == ECONNRESET;
}

int openDatagramSocket(const std::string& path) noexcept {
  sockaddr_un addr;
  socklen_t len = 0;
  if (!makeAddress(path, addr, len)) return -1;
  const int fd = ::socket(AF_UNIX, SOCK_DGRAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
  if (fd < 0) return -1;
  ::unlink(path.c_str());
  if (::bind(fd, reinterpret_cast<const sockaddr*>(&addr), len) != 0) {
    ::close(fd);
    return -1;
  }
  return fd;
}

}  // namespace

struct EmulatedBusHub::PeerTable {
  struct Peer {
    bool used = false;
    sockaddr_un addr{};
    socklen_t len = 0;
  };
  Peer peers[kMaxPeers];
};

EmulatedBusHub::EmulatedBusHub(std::string path)
    : path_(std::move(path)), peers_(std::make_unique<PeerTable>()) {}

EmulatedBusHub::~EmulatedBusHub() {
  stop();
  if (fd_ >= 0) {
    ::close(fd_);
    ::unlink(path_.c_str());
  }
}

Status EmulatedBusHub::open() noexcept {
  if (fd_ >= 0) return Status::ok();
  fd_ = openDatagramSocket(path_);
  if (fd_ < 0) return {StatusCode::kIoError, "emulated bus hub: cannot bind its socket path"};
  // The hub sends one copy per peer: give it room for bursts (the kernel caps this).
  const int sndbuf = 4 << 20;
  (void)::setsockopt(fd_, SOL_SOCKET, SO_SNDBUF, &sndbuf, sizeof sndbuf);
  return Status::ok();
}

HubStats EmulatedBusHub::stats() const noexcept {
  constexpr auto r = std::memory_order_relaxed;
  HubStats s;
  s.datagrams = stats_.datagrams.load(r);
  s.forwarded = stats_.forwarded.load(r);
  s.malformed = stats_.malformed.load(r);
  s.peer_full = stats_.peer_full.load(r);
  s.peers_joined = stats_.peers_joined.load(r);
  s.peers_left = stats_.peers_left.load(r);
  s.peers_refused = stats_.peers_refused.load(r);
  return s;
}

void EmulatedBusHub::forward(const std::uint8_t* data, std::size_t size, std::size_t from) noexcept {
  for (std::size_t i = 0; i < kMaxPeers; ++i) {
    auto& p = peers_->peers[i];
    if (!p.used || i == from) continue;
    const ssize_t n = ::sendto(fd_, data, size, MSG_DONTWAIT | MSG_NOSIGNAL,
                               reinterpret_cast<const sockaddr*>(&p.addr), p.len);
    if (n == static_cast<ssize_t>(size)) {
      ++stats_.forwarded;
    } else if (errno == EAGAIN || errno == ENOBUFS) {
      ++stats_.peer_full;
    } else {
      p.used = false;  // ECONNREFUSED / ENOENT: the peer is gone
      ++stats_.peers_left;
      peer_count_.fetch_sub(1, std::memory_order_relaxed);
    }
  }
}

std::size_t EmulatedBusHub::pump() noexcept {
  if (fd_ < 0) return 0;
  std::size_t count = 0;
  alignas(8) std::uint8_t buf[kWireFdSize + 8];
  while (true) {
    sockaddr_un from{};
    socklen_t from_len = sizeof from;
    const ssize_t n =
        ::recvfrom(fd_, buf, sizeof buf, MSG_DONTWAIT, reinterpret_cast<sockaddr*>(&from), &from_len);
    if (n < 0) break;  // EAGAIN: nothing more
    if (from_len <= offsetof(sockaddr_un, sun_path) || from.sun_path[0] == '\0') {
      ++stats_.peers_refused;  // an unbound (or abstract) sender cannot receive: ignore it
      continue;
    }
    std::size_t idx = kMaxPeers;
    std::size_t free_slot = kMaxPeers;
    for (std::size_t i = 0; i < kMaxPeers; ++i) {
      const auto& p = peers_->peers[i];
      if (p.used && p.len == from_len && std::memcmp(&p.addr, &from, from_len) == 0) {
        idx = i;
        break;
      }
      if (!p.used && free_slot == kMaxPeers) free_slot = i;
    }
    if (idx == kMaxPeers) {
      if (free_slot == kMaxPeers) {
        ++stats_.peers_refused;
        continue;
      }
      idx = free_slot;
      auto& p = peers_->peers[idx];
      p.used = true;
      p.addr = from;
      p.len = from_len;
      ++stats_.peers_joined;
      peer_count_.fetch_add(1, std::memory_order_relaxed);
    }
    if (n == 0) continue;  // hello
    const auto size = static_cast<std::size_t>(n);
    if (size != kWireClassicSize && size != kWireFdSize) {
      ++stats_.malformed;
      continue;
    }
    ++stats_.datagrams;
    ++count;
    forward(buf, size, idx);
  }
  return count;
}

Status EmulatedBusHub::start() {
  if (fd_ < 0) return {StatusCode::kUnavailable, "emulated bus hub not open"};
  if (running_.exchange(true)) return Status::ok();
  thread_ = std::thread([this] {
    while (running_.load(std::memory_order_relaxed)) {
      pollfd p{fd_, POLLIN, 0};
      if (::poll(&p, 1, 20) > 0) (void)pump();
    }
  });
  return Status::ok();
}

void EmulatedBusHub::stop() noexcept {
  if (!running_.exchange(false)) return;
  if (thread_.joinable()) thread_.join();
}

EmulatedBusPort::EmulatedBusPort(const Clock& clock, std::string hub_path, std::string port_path,
                                 const EmulatedBusOptions& options)
    : RingCanBus(clock, options),
      hub_path_(std::move(hub_path)),
      port_path_(std::move(port_path)),
      fd_frames_(options.fd) {}

EmulatedBusPort::~EmulatedBusPort() {
  if (fd_ >= 0) {
    ::close(fd_);
    // Only our own socket file: a later process may have bound its own at this path.
    struct stat st {};
    if (::stat(port_path_.c_str(), &st) == 0 && static_cast<std::uint64_t>(st.st_dev) == bound_dev_ &&
        static_cast<std::uint64_t>(st.st_ino) == bound_ino_) {
      ::unlink(port_path_.c_str());
    }
  }
}

bool EmulatedBusPort::announce() noexcept {
  sockaddr_un hub;
  socklen_t len = 0;
  if (!makeAddress(hub_path_, hub, len) ||
      ::connect(fd_, reinterpret_cast<const sockaddr*>(&hub), len) != 0 ||
      ::send(fd_, nullptr, 0, MSG_DONTWAIT | MSG_NOSIGNAL) != 0) {
    return false;
  }
  hub_ino_ = inodeAt(hub_path_);
  return true;
}

Status EmulatedBusPort::open() noexcept {
  if (fd_ >= 0) return Status::ok();
  if (liveSocketAt(port_path_)) {
    return {StatusCode::kUnavailable,
            "emulated bus port: its socket path is in use by a live port (same node id)"};
  }
  fd_ = openDatagramSocket(port_path_);
  if (fd_ < 0) return {StatusCode::kIoError, "emulated bus port: cannot bind its socket path"};
  struct stat st {};
  if (::stat(port_path_.c_str(), &st) == 0) {
    bound_dev_ = static_cast<std::uint64_t>(st.st_dev);
    bound_ino_ = static_cast<std::uint64_t>(st.st_ino);
  }
  if (!announce()) {
    ::close(fd_);
    ::unlink(port_path_.c_str());
    fd_ = -1;
    return {StatusCode::kUnavailable, "emulated bus port: no hub at the configured path"};
  }
  hub_lost_ = false;
  return Status::ok();
}

bool EmulatedBusPort::rejoin() noexcept {
  const TimePoint now = clock_.now();
  if (last_rejoin_ != TimePoint{} && now - last_rejoin_ < kReconnectInterval) return false;
  last_rejoin_ = now;
  if (!announce()) return false;
  hub_lost_ = false;
  ++stats_.reconnects;
  return true;
}

RingCanBus::WriteResult EmulatedBusPort::writeOne(const CanFrame& frame) noexcept {
  if (fd_ < 0) return WriteResult::kError;
  CanFrame f = frame;
  if (fd_frames_ && !f.fd() && f.len > kCanClassicMaxLen) f.flags |= CanFrame::kFd;
  if (!fd_frames_ && f.fd()) return WriteResult::kError;  // FD not enabled on this port
  std::uint8_t wire[kWireFdSize];
  const std::size_t size = toWire(f, wire);
  if (hub_lost_ && !rejoin()) return WriteResult::kError;
  for (int attempt = 0; attempt < 2; ++attempt) {
    const ssize_t n = ::send(fd_, wire, size, MSG_DONTWAIT | MSG_NOSIGNAL);
    if (n == static_cast<ssize_t>(size)) return WriteResult::kOk;
    if (hubGone(errno)) {
      // The hub restarted or went: re-join it now (once) and resend, else later.
      hub_lost_ = true;
      if (attempt == 0 && rejoin()) continue;
      return WriteResult::kError;
    }
    if (errno != EAGAIN && errno != ENOBUFS) return WriteResult::kError;
    if (lockstep_hub_ == nullptr) return WriteResult::kBusy;
    (void)lockstep_hub_->pump();  // the hub's queue is full: drain it in this thread, retry once
  }
  return WriteResult::kBusy;
}

void EmulatedBusPort::beforeRead() noexcept {
  if (lockstep_hub_ != nullptr) (void)lockstep_hub_->pump();
  // A port that only listens learns of a restarted hub from its socket file: another
  // inode at the hub path (looked at every kReconnectInterval).
  const TimePoint now = clock_.now();
  if (!hub_lost_ && now - last_hub_check_ >= kReconnectInterval) {
    last_hub_check_ = now;
    hub_lost_ = inodeAt(hub_path_) != hub_ino_;
  }
  if (hub_lost_) (void)rejoin();
}

RingCanBus::ReadResult EmulatedBusPort::readOne(CanFrame& out) noexcept {
  if (fd_ < 0) return ReadResult::kError;
  alignas(8) std::uint8_t buf[kWireFdSize + 8];
  const ssize_t n = ::recv(fd_, buf, sizeof buf, MSG_DONTWAIT);
  if (n < 0) {
    if (errno == EAGAIN || errno == EWOULDBLOCK) return ReadResult::kNone;
    if (hubGone(errno)) hub_lost_ = true;
    return ReadResult::kError;
  }
  CanFrame f;
  if (!fromWire(buf, static_cast<std::size_t>(n), f) || (f.fd() && !fd_frames_)) {
    ++stats_.rx_malformed;
    return ReadResult::kSkipped;
  }
  if ((f.flags & CanFrame::kError) != 0) {
    ++stats_.rx_error_frames;
    return ReadResult::kSkipped;
  }
  if (!passesFilters(f, filters_, filter_count_)) {
    ++stats_.rx_filtered;
    return ReadResult::kSkipped;
  }
  f.stamp = clock_.now();
  out = f;
  return ReadResult::kFrame;
}

bool EmulatedBusPort::waitReadable(Duration timeout) noexcept {
  if (fd_ < 0) return false;
  pollfd p{fd_, POLLIN, 0};
  const auto ms = std::chrono::duration_cast<std::chrono::milliseconds>(timeout).count();
  return ::poll(&p, 1, static_cast<int>(std::min<std::int64_t>(ms, 60000))) > 0;
}

Status EmulatedBusPort::setFilters(const CanFilter* filters, std::size_t count) noexcept {
  if (count > kMaxFilters) return {StatusCode::kOutOfRange, "too many CAN filters"};
  for (std::size_t i = 0; i < count; ++i) filters_[i] = filters[i];
  filter_count_ = count;
  return Status::ok();
}

}  // namespace snbv
