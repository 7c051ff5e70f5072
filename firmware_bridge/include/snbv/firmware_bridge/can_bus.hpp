#pragma once
/// CanBus: the one small interface every CAN transport implements (SocketCAN on the
/// vehicle, the emulated bus where the kernel has no AF_CAN). The codecs above it are the
/// same for both.
///
/// RingCanBus holds what both share: a fixed-size TX ring with a bounded retry when the
/// socket is busy (ENOBUFS / EAGAIN: kept and retried until `tx_retry_timeout` on the
/// injected clock, then dropped and counted), a fixed-size RX ring, and the counters.
/// No allocation after construction. One thread uses a bus at a time.

#include <cstddef>
#include <cstdint>

#include "snbv/common/clock.hpp"
#include "snbv/common/spsc_ring.hpp"
#include "snbv/common/status.hpp"
#include "snbv/firmware_bridge/can_frame.hpp"

namespace snbv {

struct BusStats {
  std::uint64_t tx_frames = 0;           ///< frames handed to the socket
  std::uint64_t tx_busy = 0;             ///< writes refused with ENOBUFS/EAGAIN (retried)
  std::uint64_t tx_dropped_timeout = 0;  ///< frames dropped after the retry deadline
  std::uint64_t tx_dropped_full = 0;     ///< frames refused because the TX ring was full
  std::uint64_t tx_errors = 0;           ///< other write errors (frame dropped)
  std::uint64_t rx_frames = 0;           ///< frames delivered
  std::uint64_t rx_filtered = 0;         ///< frames refused by the filters (user-space filtering)
  std::uint64_t rx_malformed = 0;        ///< datagrams that are not a kernel CAN frame
  std::uint64_t rx_error_frames = 0;     ///< controller error frames (counted, not delivered)
  std::uint64_t rx_kernel_dropped = 0;   ///< frames the kernel dropped (SO_RXQ_OVFL)
  std::uint64_t rx_errors = 0;           ///< read errors
  std::uint64_t reconnects = 0;          ///< emulated bus: re-joined a restarted hub
  std::size_t tx_high_water = 0;
  std::size_t rx_high_water = 0;
};

class CanBus {
 public:
  virtual ~CanBus() = default;
  /// Queues `frame` for transmission and writes whatever the socket accepts now.
  /// kResourceExhausted when the TX ring is full (counted). Non-blocking.
  [[nodiscard]] virtual Status send(const CanFrame& frame) noexcept = 0;
  /// Retries queued frames (call once per cycle). Non-blocking.
  virtual void flush() noexcept = 0;
  /// Moves the next received frame that passes the filters into `out`; false when there
  /// is none. Non-blocking; the frame's stamp is its reception time on the bus's clock.
  [[nodiscard]] virtual bool receive(CanFrame& out) noexcept = 0;
  /// Blocks up to `timeout` (real time, poll(2)) until a frame may be readable. For
  /// threaded runners only; lockstep code never waits.
  virtual bool waitReadable(Duration timeout) noexcept = 0;
  /// Replaces the receive filters (at most kMaxFilters; SocketCAN semantics).
  [[nodiscard]] virtual Status setFilters(const CanFilter* filters, std::size_t count) noexcept = 0;
  [[nodiscard]] virtual BusStats stats() const noexcept = 0;

  static constexpr std::size_t kMaxFilters = 16;
};

struct RingCanBusOptions {
  std::size_t tx_ring = 256;                                  ///< frames
  std::size_t rx_ring = 256;                                  ///< frames
  Duration tx_retry_timeout = std::chrono::milliseconds(10);  ///< ENOBUFS retry budget per frame
};

/// Shared ring and retry logic; a transport supplies writeOne/readOne.
class RingCanBus : public CanBus {
 public:
  RingCanBus(const Clock& clock, const RingCanBusOptions& options);

  [[nodiscard]] Status send(const CanFrame& frame) noexcept override;
  void flush() noexcept override;
  [[nodiscard]] bool receive(CanFrame& out) noexcept override;
  [[nodiscard]] BusStats stats() const noexcept override;

 protected:
  enum class WriteResult : std::uint8_t { kOk, kBusy, kError };
  enum class ReadResult : std::uint8_t { kFrame, kNone, kSkipped, kError };
  /// Writes one frame to the socket, non-blocking.
  virtual WriteResult writeOne(const CanFrame& frame) noexcept = 0;
  /// Reads one frame from the socket, non-blocking; kSkipped for a frame that was
  /// counted and refused (filtered, error frame, malformed).
  virtual ReadResult readOne(CanFrame& out) noexcept = 0;
  /// Called before reading (the emulated bus's lockstep hub forwards pending datagrams).
  virtual void beforeRead() noexcept {}

  const Clock& clock_;
  BusStats stats_{};

 private:
  struct TxItem {
    CanFrame frame;
    TimePoint deadline{};
  };
  Duration retry_timeout_;
  SpscRing<TxItem> tx_;
  SpscRing<CanFrame> rx_;
  TxItem pending_{};
  bool has_pending_ = false;
};

}  // namespace snbv
