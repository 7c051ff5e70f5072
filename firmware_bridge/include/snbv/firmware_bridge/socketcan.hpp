#pragma once
/// SocketCAN transport (the vehicle): a CAN_RAW socket on one interface, with kernel
/// id/mask filters for the expected traffic, SO_TIMESTAMPNS reception stamps (mapped onto
/// the injected clock), controller error frames received and counted, kernel drops
/// counted (SO_RXQ_OVFL), ENOBUFS retried within a bounded deadline (RingCanBus), and
/// optional CAN FD (CAN_RAW_FD_FRAMES). Kernel headers stay inside the .cpp.

#include <string>

#include "snbv/firmware_bridge/can_bus.hpp"

namespace snbv {

struct SocketCanOptions : RingCanBusOptions {
  bool fd = false;  ///< enable CAN FD frames on the socket
};

class SocketCanBus final : public RingCanBus {
 public:
  SocketCanBus(const Clock& clock, std::string interface, const SocketCanOptions& options = {});
  ~SocketCanBus() override;
  SocketCanBus(const SocketCanBus&) = delete;
  SocketCanBus& operator=(const SocketCanBus&) = delete;

  /// Opens and binds the socket. kUnavailable when the kernel has no AF_CAN (message
  /// "no AF_CAN") or the interface does not exist; kIoError for other failures.
  [[nodiscard]] Status open() noexcept;
  /// True when this kernel can create AF_CAN sockets at all.
  [[nodiscard]] static bool kernelHasAfCan() noexcept;

  bool waitReadable(Duration timeout) noexcept override;
  /// Installs the filters in the kernel (CAN_RAW_FILTER), so foreign traffic never
  /// reaches user space. Filters set before open() are kept and installed by open().
  [[nodiscard]] Status setFilters(const CanFilter* filters, std::size_t count) noexcept override;

 protected:
  WriteResult writeOne(const CanFrame& frame) noexcept override;
  ReadResult readOne(CanFrame& out) noexcept override;

 private:
  std::string interface_;
  bool fd_frames_;
  int fd_ = -1;
  std::uint32_t last_overflow_ = 0;
  CanFilter filters_[kMaxFilters] = {};
  std::size_t filter_count_ = 0;
  [[nodiscard]] Status applyFilters() noexcept;
};

}  // namespace snbv
