#pragma once
/// SerialTransport: MAVLink 2 over a UART (the companion's usual wiring to an autopilot's
/// TELEM2: ArduPilot SERIALn_PROTOCOL 2, PX4 MAV_1_CONFIG TELEM2). termios raw mode, 8N1,
/// no flow control, non-blocking, the configured baud (one of supportedBaud()).
///
/// Output goes into a fixed byte ring (`tx_buffer_bytes`, allocated at construction) and is
/// written as fast as the device takes it: a frame that does not fit whole is dropped and
/// counted (never half a frame on the wire). Input is read each poll() (at most
/// `kMaxReadsPerPoll` reads of 512 bytes, so one cycle stays bounded) and handed to the
/// link's stream parser as is: the parser resynchronises after garbage and counts it.
/// A read error or hang-up (EIO: the USB adapter unplugged) is counted; the device is
/// reopened at most once a second. One thread at a time; allocation-free after open().

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "snbv/firmware_bridge/link_transport.hpp"

namespace snbv {

struct SerialOptions {
  std::string device;                  ///< e.g. /dev/ttyTHS1, /dev/ttyUSB0, or a pty's slave
  int baud = 921600;                   ///< one of SerialTransport::supportedBaud()
  std::size_t tx_buffer_bytes = 4096;  ///< output ring
};

struct SerialStats {
  std::uint64_t write_again = 0;   ///< writes refused with EAGAIN (kept and retried)
  std::uint64_t reopens = 0;       ///< the device was opened again after an error
  std::uint64_t hangups = 0;       ///< reads that saw the device go away (EIO, ENXIO, ENODEV)
  std::uint64_t write_errors = 0;  ///< writes that failed otherwise (the device is reopened)
};

class SerialTransport final : public LinkTransport {
 public:
  static constexpr int kMaxReadsPerPoll = 16;
  /// True for the bauds termios can set (9600 ... 3000000).
  [[nodiscard]] static bool supportedBaud(int baud) noexcept;

  explicit SerialTransport(const SerialOptions& options);
  ~SerialTransport() override;
  SerialTransport(const SerialTransport&) = delete;
  SerialTransport& operator=(const SerialTransport&) = delete;

  /// Opens and configures the device (raw 8N1, baud). kInvalidArgument for an unsupported
  /// baud; kIoError naming the device and errno otherwise.
  [[nodiscard]] Status open() noexcept;
  /// Takes an open descriptor (a pty's master end in tests: the emulated autopilot's UART)
  /// and configures it like open(); the transport closes it. It is not reopened on error.
  [[nodiscard]] Status adopt(int fd) noexcept;
  [[nodiscard]] bool isOpen() const noexcept { return fd_ >= 0; }
  /// The descriptor, for poll(2) in a runner that waits for input (-1 when closed).
  [[nodiscard]] int fd() const noexcept { return fd_; }

  [[nodiscard]] Status sendFrame(const std::uint8_t* frame, std::size_t size) noexcept override;
  void poll(TransportEvents& events, TimePoint now) noexcept override;
  [[nodiscard]] TransportStats stats() const noexcept override {
    TransportStats s = stats_;
    s.reconnects = serial_stats_.reopens;
    return s;
  }
  [[nodiscard]] const char* name() const noexcept override { return "serial"; }
  [[nodiscard]] const SerialStats& serialStats() const noexcept { return serial_stats_; }
  /// Bytes waiting in the output ring.
  [[nodiscard]] std::size_t queued() const noexcept { return tx_size_; }

 private:
  void flush() noexcept;
  void closeFd() noexcept;
  [[nodiscard]] Status configure(int fd) noexcept;

  SerialOptions options_;
  int fd_ = -1;
  std::vector<std::uint8_t> tx_;  // ring, sized at construction
  std::size_t tx_head_ = 0;
  std::size_t tx_size_ = 0;
  bool failed_ = false;
  bool adopted_ = false;
  TimePoint failed_at_{};
  TransportStats stats_{};
  SerialStats serial_stats_{};
};

}  // namespace snbv
