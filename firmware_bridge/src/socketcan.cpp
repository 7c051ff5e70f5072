#include "snbv/firmware_bridge/socketcan.hpp"

#include <linux/can.h>
#include <linux/can/error.h>
#include <linux/can/raw.h>
#include <net/if.h>
#include <poll.h>
#include <sys/ioctl.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <ctime>

namespace snbv {

// The emulated bus and the codecs use the kernel layouts byte for byte.
static_assert(sizeof(can_frame) == kWireClassicSize);
static_assert(sizeof(canfd_frame) == kWireFdSize);
static_assert(offsetof(can_frame, data) == 8 && offsetof(canfd_frame, data) == 8);
static_assert(CAN_EFF_FLAG == CanFilter::kEffFlag && CAN_RTR_FLAG == CanFilter::kRtrFlag);

SocketCanBus::SocketCanBus(const Clock& clock, std::string interface, const SocketCanOptions& options)
    : RingCanBus(clock, options), interface_(std::move(interface)), fd_frames_(options.fd) {}

SocketCanBus::~SocketCanBus() {
  if (fd_ >= 0) ::close(fd_);
}

bool SocketCanBus::kernelHasAfCan() noexcept {
  const int fd = ::socket(PF_CAN, SOCK_RAW | SOCK_CLOEXEC, CAN_RAW);
  if (fd < 0) return false;
  ::close(fd);
  return true;
}

Status SocketCanBus::open() noexcept {
  if (fd_ >= 0) return Status::ok();
  const int fd = ::socket(PF_CAN, SOCK_RAW | SOCK_NONBLOCK | SOCK_CLOEXEC, CAN_RAW);
  if (fd < 0) return {StatusCode::kUnavailable, "no AF_CAN"};
  ifreq ifr{};
  if (interface_.empty() || interface_.size() >= sizeof(ifr.ifr_name)) {
    ::close(fd);
    return {StatusCode::kInvalidArgument, "bad CAN interface name"};
  }
  std::memcpy(ifr.ifr_name, interface_.c_str(), interface_.size() + 1);
  if (::ioctl(fd, SIOCGIFINDEX, &ifr) != 0) {
    ::close(fd);
    return {StatusCode::kUnavailable, "CAN interface not found"};
  }
  const int on = 1;
  if (fd_frames_ && ::setsockopt(fd, SOL_CAN_RAW, CAN_RAW_FD_FRAMES, &on, sizeof on) != 0) {
    ::close(fd);
    return {StatusCode::kUnavailable, "CAN FD not supported on this interface"};
  }
  const can_err_mask_t err_mask = CAN_ERR_MASK;  // every error class: counted
  bool ok = ::setsockopt(fd, SOL_CAN_RAW, CAN_RAW_ERR_FILTER, &err_mask, sizeof err_mask) == 0;
  ok = ok && ::setsockopt(fd, SOL_SOCKET, SO_TIMESTAMPNS, &on, sizeof on) == 0;
  (void)::setsockopt(fd, SOL_SOCKET, SO_RXQ_OVFL, &on, sizeof on);  // optional: drop counter
  sockaddr_can addr{};
  addr.can_family = AF_CAN;
  addr.can_ifindex = ifr.ifr_ifindex;
  ok = ok && ::bind(fd, reinterpret_cast<const sockaddr*>(&addr), sizeof addr) == 0;
  if (!ok) {
    ::close(fd);
    return {StatusCode::kIoError, "cannot configure or bind the CAN socket"};
  }
  fd_ = fd;
  return applyFilters();
}

Status SocketCanBus::setFilters(const CanFilter* filters, std::size_t count) noexcept {
  if (count > kMaxFilters) return {StatusCode::kOutOfRange, "too many CAN filters"};
  for (std::size_t i = 0; i < count; ++i) filters_[i] = filters[i];
  filter_count_ = count;
  return fd_ >= 0 ? applyFilters() : Status::ok();
}

Status SocketCanBus::applyFilters() noexcept {
  can_filter k[kMaxFilters];
  for (std::size_t i = 0; i < filter_count_; ++i) {
    k[i].can_id = filters_[i].id;
    k[i].can_mask = filters_[i].mask;
  }
  // An empty list means "everything", as for the emulated bus (the kernel default).
  can_filter all{0, 0};
  const void* data = filter_count_ == 0 ? static_cast<const void*>(&all) : static_cast<const void*>(k);
  const auto size = static_cast<socklen_t>(sizeof(can_filter) * std::max<std::size_t>(filter_count_, 1));
  if (::setsockopt(fd_, SOL_CAN_RAW, CAN_RAW_FILTER, data, size) != 0) {
    return {StatusCode::kIoError, "CAN_RAW_FILTER refused"};
  }
  return Status::ok();
}

RingCanBus::WriteResult SocketCanBus::writeOne(const CanFrame& frame) noexcept {
  if (fd_ < 0) return WriteResult::kError;
  if (frame.fd() && !fd_frames_) return WriteResult::kError;
  std::uint8_t wire[kWireFdSize];
  const std::size_t size = toWire(frame, wire);
  const ssize_t n = ::write(fd_, wire, size);
  if (n == static_cast<ssize_t>(size)) return WriteResult::kOk;
  if (n < 0 && (errno == ENOBUFS || errno == EAGAIN)) return WriteResult::kBusy;
  return WriteResult::kError;
}

RingCanBus::ReadResult SocketCanBus::readOne(CanFrame& out) noexcept {
  if (fd_ < 0) return ReadResult::kError;
  alignas(8) std::uint8_t buf[kWireFdSize];
  alignas(cmsghdr) std::uint8_t control[CMSG_SPACE(sizeof(timespec)) + CMSG_SPACE(sizeof(std::uint32_t))];
  iovec iov{buf, sizeof buf};
  msghdr msg{};
  msg.msg_iov = &iov;
  msg.msg_iovlen = 1;
  msg.msg_control = control;
  msg.msg_controllen = sizeof control;
  const ssize_t n = ::recvmsg(fd_, &msg, MSG_DONTWAIT);
  if (n < 0) return (errno == EAGAIN || errno == EWOULDBLOCK) ? ReadResult::kNone : ReadResult::kError;
  const TimePoint now = clock_.now();
  TimePoint stamp = now;
  for (cmsghdr* c = CMSG_FIRSTHDR(&msg); c != nullptr; c = CMSG_NXTHDR(&msg, c)) {
    if (c->cmsg_level != SOL_SOCKET) continue;
    if (c->cmsg_type == SO_TIMESTAMPNS) {
      timespec ts;
      std::memcpy(&ts, CMSG_DATA(c), sizeof ts);
      // The kernel stamps in CLOCK_REALTIME: carry the frame's age onto our clock.
      timespec real;
      ::clock_gettime(CLOCK_REALTIME, &real);
      const std::int64_t age_ns = (real.tv_sec - ts.tv_sec) * 1'000'000'000LL + (real.tv_nsec - ts.tv_nsec);
      if (age_ns > 0 && age_ns < 1'000'000'000LL) stamp = now - Duration(age_ns);
    } else if (c->cmsg_type == SO_RXQ_OVFL) {
      std::uint32_t dropped = 0;
      std::memcpy(&dropped, CMSG_DATA(c), sizeof dropped);
      stats_.rx_kernel_dropped += dropped - last_overflow_;
      last_overflow_ = dropped;
    }
  }
  CanFrame f;
  if (!fromWire(buf, static_cast<std::size_t>(n), f)) {
    ++stats_.rx_malformed;
    return ReadResult::kSkipped;
  }
  if ((f.flags & CanFrame::kError) != 0) {
    ++stats_.rx_error_frames;
    return ReadResult::kSkipped;
  }
  f.stamp = stamp;
  out = f;
  return ReadResult::kFrame;
}

bool SocketCanBus::waitReadable(Duration timeout) noexcept {
  if (fd_ < 0) return false;
  pollfd p{fd_, POLLIN, 0};
  const auto ms = std::chrono::duration_cast<std::chrono::milliseconds>(timeout).count();
  return ::poll(&p, 1, static_cast<int>(std::min<std::int64_t>(ms, 60000))) > 0;
}

}  // namespace snbv
