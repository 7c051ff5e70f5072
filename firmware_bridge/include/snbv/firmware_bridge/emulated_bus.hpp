#pragma once
/// The emulated CAN bus for machines without AF_CAN (CAN.md "Transports"): AF_UNIX
/// SOCK_DGRAM datagrams that carry the exact 16-byte `struct can_frame` (72-byte
/// `canfd_frame`) bytes. A hub socket fans every frame out to every other peer; each port
/// filters in user space with SocketCAN's id/mask rule.
///
/// Protocol: a port binds its own socket path, connects to the hub path and announces
/// itself with an empty datagram; the hub learns peers from the source addresses of the
/// datagrams it receives and forgets a peer whose socket is gone.
///
/// A restarted hub (the SIL world process restarted) binds a new socket at the same
/// path: a port's send to the old one fails (ECONNREFUSED), or a reading port finds
/// another socket file at the hub path (inode and change time, looked at every
/// kReconnectInterval), and the
/// port connects and announces itself again, at most every kReconnectInterval, counted in
/// BusStats::reconnects; frames lost meanwhile are counted as tx_errors, as on a
/// SocketCAN interface that is down, and the link's supervision sees the gap.
/// A port's socket path is its node's: open() refuses a path where another live port is
/// bound (a second process with the same node id), and a port removes its socket file
/// at close only if the file is still the one it bound.
///
/// The hub runs either on its own thread (start()/stop(), separate processes) or, in
/// lockstep SIL and tests, inside the caller's thread: a port given the hub with
/// setLockstepHub() pumps it before every read and when the hub's queue is full, so
/// delivery is deterministic without any thread or sleep.

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <thread>

#include "snbv/firmware_bridge/can_bus.hpp"

namespace snbv {

struct HubStats {
  std::uint64_t datagrams = 0;  ///< frames received by the hub
  std::uint64_t forwarded = 0;  ///< copies sent to peers
  std::uint64_t malformed = 0;  ///< datagrams that are no CAN frame (not forwarded)
  std::uint64_t peer_full = 0;  ///< copies dropped: the peer's queue was full
  std::uint64_t peers_joined = 0;
  std::uint64_t peers_left = 0;
  std::uint64_t peers_refused = 0;  ///< no free peer slot, or an unbound sender
};

class EmulatedBusHub {
 public:
  static constexpr std::size_t kMaxPeers = 16;

  /// `path`: the hub's socket path (at most 107 bytes); an old socket file there is replaced.
  explicit EmulatedBusHub(std::string path);
  ~EmulatedBusHub();
  EmulatedBusHub(const EmulatedBusHub&) = delete;
  EmulatedBusHub& operator=(const EmulatedBusHub&) = delete;

  /// Creates and binds the socket. kIoError with errno text logged by the caller.
  [[nodiscard]] Status open() noexcept;
  /// Forwards every datagram waiting at the hub; returns how many. Non-blocking,
  /// allocation-free. In lockstep mode, call from the one simulation thread only.
  std::size_t pump() noexcept;
  /// Runs pump() on a thread of its own (poll(2) wakes it) until stop().
  [[nodiscard]] Status start();
  void stop() noexcept;

  [[nodiscard]] const std::string& path() const noexcept { return path_; }
  /// Peers and counters: relaxed atomics, readable from any thread while the hub thread
  /// runs (each value is exact; the set is a snapshot only when the hub is idle).
  [[nodiscard]] std::size_t peerCount() const noexcept { return peer_count_.load(std::memory_order_relaxed); }
  [[nodiscard]] HubStats stats() const noexcept;

 private:
  struct PeerTable;
  void forward(const std::uint8_t* data, std::size_t size, std::size_t from) noexcept;

  std::string path_;
  int fd_ = -1;
  std::unique_ptr<PeerTable> peers_;  // fixed table, allocated in the constructor
  struct Counters {
    std::atomic<std::uint64_t> datagrams{0}, forwarded{0}, malformed{0}, peer_full{0}, peers_joined{0},
        peers_left{0}, peers_refused{0};
  };
  Counters stats_;
  std::atomic<std::size_t> peer_count_{0};
  std::atomic<bool> running_{false};
  std::thread thread_;
};

struct EmulatedBusOptions : RingCanBusOptions {
  bool fd = false;  ///< send CAN FD frames as 72-byte canfd_frame datagrams
};

class EmulatedBusPort final : public RingCanBus {
 public:
  /// `hub_path`: the hub's socket; `port_path`: this port's socket (at most 107 bytes; an
  /// old socket file there is replaced).
  EmulatedBusPort(const Clock& clock, std::string hub_path, std::string port_path,
                  const EmulatedBusOptions& options = {});
  ~EmulatedBusPort() override;
  EmulatedBusPort(const EmulatedBusPort&) = delete;
  EmulatedBusPort& operator=(const EmulatedBusPort&) = delete;

  /// Shortest time between two attempts to re-join the hub.
  static constexpr Duration kReconnectInterval = std::chrono::milliseconds(100);

  /// Binds, connects to the hub and announces the port. kUnavailable when there is no hub,
  /// or when a live port is bound at port_path already (another process with this node).
  [[nodiscard]] Status open() noexcept;
  /// In-process lockstep: pump `hub` before reads and when its queue is full.
  void setLockstepHub(EmulatedBusHub* hub) noexcept { lockstep_hub_ = hub; }

  bool waitReadable(Duration timeout) noexcept override;
  [[nodiscard]] Status setFilters(const CanFilter* filters, std::size_t count) noexcept override;

 protected:
  WriteResult writeOne(const CanFrame& frame) noexcept override;
  ReadResult readOne(CanFrame& out) noexcept override;
  void beforeRead() noexcept override;

 private:
  /// Connects to the hub path again and announces the port; rate-limited.
  bool rejoin() noexcept;
  bool announce() noexcept;

  std::string hub_path_;
  std::string port_path_;
  bool fd_frames_;
  int fd_ = -1;
  std::uint64_t bound_dev_ = 0;  ///< the socket file this port bound (removed at close only if still it)
  std::uint64_t bound_ino_ = 0;
  bool hub_lost_ = false;  ///< a send found the hub gone; rejoin() until it is back
  TimePoint last_rejoin_{};
  std::uint64_t hub_ino_ = 0;  ///< identity of the hub socket joined (another one: the hub restarted)
  TimePoint last_hub_check_{};
  EmulatedBusHub* lockstep_hub_ = nullptr;
  CanFilter filters_[kMaxFilters] = {};
  std::size_t filter_count_ = 0;
};

}  // namespace snbv
