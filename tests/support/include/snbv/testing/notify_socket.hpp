#pragma once
/// The service manager's end of NOTIFY_SOCKET (sd_notify(3)): an AF_UNIX datagram socket
/// bound at a path, which a test hands to the process under test (the environment variable
/// NOTIFY_SOCKET) and reads back: single datagrams, or every line that came with its arrival
/// time, or the latest STATUS= text. Test support only; header-only.

#include <sys/socket.h>
#include <sys/time.h>
#include <sys/un.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstring>
#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace snbv::testing {

class NotifySocket {
 public:
  /// Binds `path` (removed first); each read waits up to `receive_timeout` for a datagram.
  explicit NotifySocket(std::string path,
                        std::chrono::microseconds receive_timeout = std::chrono::milliseconds(50))
      : path_(std::move(path)) {
    ::unlink(path_.c_str());
    fd_ = ::socket(AF_UNIX, SOCK_DGRAM | SOCK_CLOEXEC, 0);
    sockaddr_un addr{};
    addr.sun_family = AF_UNIX;
    std::strncpy(addr.sun_path, path_.c_str(), sizeof addr.sun_path - 1);
    bound_ = fd_ >= 0 && ::bind(fd_, reinterpret_cast<sockaddr*>(&addr), sizeof addr) == 0;
    const auto us = receive_timeout.count();
    timeval tv{static_cast<time_t>(us / 1000000), static_cast<suseconds_t>(us % 1000000)};
    ::setsockopt(fd_, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
  }
  ~NotifySocket() {
    if (fd_ >= 0) ::close(fd_);
    ::unlink(path_.c_str());
  }
  NotifySocket(const NotifySocket&) = delete;
  NotifySocket& operator=(const NotifySocket&) = delete;

  [[nodiscard]] bool bound() const { return bound_; }
  [[nodiscard]] const std::string& path() const { return path_; }

  /// One datagram, or "" when none came within the receive timeout.
  std::string receive() {
    char buf[1024];
    const ssize_t n = ::recv(fd_, buf, sizeof buf, 0);
    return n > 0 ? std::string(buf, static_cast<std::size_t>(n)) : std::string();
  }

  /// Reads what came (waiting up to the receive timeout for the first datagram): each line
  /// of each datagram into `lines` with its arrival time [s, steady clock], STATUS= texts
  /// also into `statuses`.
  void poll() {
    for (std::string text = receive(); !text.empty(); text = receive()) {
      const double t =
          std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
      std::size_t start = 0;
      while (start < text.size()) {
        const std::size_t end = std::min(text.find('\n', start), text.size());
        std::string line = text.substr(start, end - start);
        if (line.rfind("STATUS=", 0) == 0) statuses.push_back(line.substr(7));
        lines.emplace_back(t, std::move(line));
        start = end + 1;
      }
    }
  }

  /// A line that came so far begins with `prefix`.
  [[nodiscard]] bool has(const std::string& prefix) const {
    return std::any_of(lines.begin(), lines.end(),
                       [&](const auto& m) { return m.second.rfind(prefix, 0) == 0; });
  }

  /// Polls until the latest STATUS text satisfies `pred`, or `timeout` passes.
  bool waitStatus(const std::function<bool(const std::string&)>& pred,
                  std::chrono::duration<double> timeout) {
    const auto until = std::chrono::steady_clock::now() + timeout;
    while (std::chrono::steady_clock::now() < until) {
      poll();
      if (!statuses.empty() && pred(statuses.back())) return true;
    }
    return false;
  }

  std::vector<std::pair<double, std::string>> lines;  ///< every line, with its arrival time
  std::vector<std::string> statuses;                  ///< the STATUS= texts, latest last

 private:
  std::string path_;
  int fd_ = -1;
  bool bound_ = false;
};

}  // namespace snbv::testing
