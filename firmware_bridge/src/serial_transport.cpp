#include "snbv/firmware_bridge/serial_transport.hpp"

#include <fcntl.h>
#include <poll.h>
#include <termios.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

namespace snbv {
namespace {

struct BaudWord {
  int baud;
  speed_t word;
};
constexpr BaudWord kBauds[] = {
    {9600, B9600},       {19200, B19200},     {38400, B38400},     {57600, B57600},     {115200, B115200},
    {230400, B230400},   {460800, B460800},   {500000, B500000},   {576000, B576000},   {921600, B921600},
    {1000000, B1000000}, {1500000, B1500000}, {2000000, B2000000}, {3000000, B3000000},
};

bool baudWord(int baud, speed_t& out) noexcept {
  for (const BaudWord& b : kBauds) {
    if (b.baud == baud) {
      out = b.word;
      return true;
    }
  }
  return false;
}

constexpr std::size_t kReadChunk = 512;
constexpr Duration kReopenInterval = std::chrono::seconds(1);

}  // namespace

bool SerialTransport::supportedBaud(int baud) noexcept {
  speed_t w;
  return baudWord(baud, w);
}

SerialTransport::SerialTransport(const SerialOptions& options)
    : options_(options), tx_(std::max<std::size_t>(options.tx_buffer_bytes, 512)) {}

SerialTransport::~SerialTransport() {
  closeFd();
}

void SerialTransport::closeFd() noexcept {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
}

Status SerialTransport::configure(int fd) noexcept {
  speed_t speed;
  if (!baudWord(options_.baud, speed)) return {StatusCode::kInvalidArgument, "serial: unsupported baud"};
  termios t{};
  if (::tcgetattr(fd, &t) != 0) return {StatusCode::kIoError, std::strerror(errno)};
  ::cfmakeraw(&t);  // no echo, no line discipline, no CR/LF mapping, 8 bits
  t.c_cflag &= ~static_cast<tcflag_t>(CSTOPB | PARENB | CRTSCTS | CSIZE);
  t.c_cflag |= CS8 | CLOCAL | CREAD;  // 8N1, ignore modem lines
  t.c_cc[VMIN] = 0;
  t.c_cc[VTIME] = 0;
  ::cfsetispeed(&t, speed);
  ::cfsetospeed(&t, speed);
  if (::tcsetattr(fd, TCSANOW, &t) != 0) return {StatusCode::kIoError, std::strerror(errno)};
  return Status::ok();
}

Status SerialTransport::open() noexcept {
  if (!supportedBaud(options_.baud)) return {StatusCode::kInvalidArgument, "serial: unsupported baud"};
  closeFd();
  const int fd = ::open(options_.device.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) return {StatusCode::kIoError, std::strerror(errno)};
  if (Status s = configure(fd); !s.isOk()) {
    ::close(fd);
    return s;
  }
  fd_ = fd;
  failed_ = false;
  return Status::ok();
}

Status SerialTransport::adopt(int fd) noexcept {
  closeFd();
  const int flags = ::fcntl(fd, F_GETFL);
  if (flags < 0 || ::fcntl(fd, F_SETFL, flags | O_NONBLOCK) != 0)
    return {StatusCode::kIoError, std::strerror(errno)};
  if (Status s = configure(fd); !s.isOk()) return s;
  fd_ = fd;
  adopted_ = true;
  failed_ = false;
  return Status::ok();
}

Status SerialTransport::sendFrame(const std::uint8_t* frame, std::size_t size) noexcept {
  if (size == 0) return Status::ok();
  if (size > tx_.size() - tx_size_) {
    ++stats_.tx_dropped;  // never half a frame: the autopilot's parser would lose the next one too
    return {StatusCode::kResourceExhausted, "serial: output ring full"};
  }
  std::size_t tail = (tx_head_ + tx_size_) % tx_.size();
  for (std::size_t i = 0; i < size; ++i) {
    tx_[tail] = frame[i];
    tail = tail + 1 == tx_.size() ? 0 : tail + 1;
  }
  tx_size_ += size;
  stats_.tx_high_water = std::max(stats_.tx_high_water, tx_size_);
  ++stats_.tx_frames;
  flush();
  return fd_ >= 0 ? Status::ok() : Status{StatusCode::kIoError, "serial: device not open"};
}

void SerialTransport::flush() noexcept {
  while (fd_ >= 0 && tx_size_ > 0) {
    const std::size_t run = std::min(tx_size_, tx_.size() - tx_head_);
    const ssize_t n = ::write(fd_, tx_.data() + tx_head_, run);
    if (n < 0) {
      if (errno == EAGAIN || errno == EWOULDBLOCK) {
        ++serial_stats_.write_again;
      } else if (errno != EINTR) {
        ++serial_stats_.write_errors;
        failed_ = true;
      }
      return;
    }
    const auto written = static_cast<std::size_t>(n);
    tx_head_ = (tx_head_ + written) % tx_.size();
    tx_size_ -= written;
    stats_.tx_bytes += written;
    if (written < run) return;  // the device's buffer is full: the rest next cycle
  }
}

void SerialTransport::poll(TransportEvents& events, TimePoint now) noexcept {
  if (failed_ && adopted_) return;  // nothing to reopen
  if (failed_) {
    // The device went away (a USB adapter unplugged, a pty closed): try again, at most once a second.
    if (now - failed_at_ < kReopenInterval) return;
    failed_at_ = now;
    if (!open().isOk()) {
      failed_ = true;
      return;
    }
    ++serial_stats_.reopens;
  }
  if (fd_ < 0) return;
  flush();
  std::uint8_t buf[kReadChunk];
  for (int i = 0; i < kMaxReadsPerPoll; ++i) {
    const ssize_t n = ::read(fd_, buf, sizeof buf);
    if (n > 0) {
      const auto got = static_cast<std::size_t>(n);
      stats_.rx_bytes += got;
      stats_.rx_high_water = std::max(stats_.rx_high_water, got);
      events.onMavlinkBytes(buf, got, now);
      if (got < sizeof buf) return;
      continue;
    }
    if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR)) return;
    // With VMIN = VTIME = 0 a tty read returns 0 when nothing is there, and also once it
    // hung up: poll(2) tells them apart.
    if (n == 0) {
      pollfd pfd{fd_, POLLIN, 0};
      if (::poll(&pfd, 1, 0) <= 0 || (pfd.revents & (POLLHUP | POLLERR | POLLNVAL)) == 0) return;
    }
    // EIO / ENXIO / ENODEV: the device went away (a USB adapter unplugged, a pty's master closed).
    ++serial_stats_.hangups;
    ++stats_.rx_errors;
    failed_ = true;
    failed_at_ = now;
    return;
  }
}

}  // namespace snbv
