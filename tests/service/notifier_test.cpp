// SystemdNotifier against a fake service manager: an AF_UNIX datagram socket named by
// NOTIFY_SOCKET, exactly what systemd provides to a Type=notify service.
#include "snbv/service/notifier.hpp"

#include <gtest/gtest.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include <cstdlib>
#include <cstring>
#include <string>

namespace {

class FakeNotifySocket {
 public:
  FakeNotifySocket() {
    path_ = ::testing::TempDir() + "/snbv-notify-" + std::to_string(::getpid());
    ::unlink(path_.c_str());
    fd_ = ::socket(AF_UNIX, SOCK_DGRAM | SOCK_CLOEXEC, 0);
    sockaddr_un addr{};
    addr.sun_family = AF_UNIX;
    std::strncpy(addr.sun_path, path_.c_str(), sizeof addr.sun_path - 1);
    bound_ = ::bind(fd_, reinterpret_cast<sockaddr*>(&addr), sizeof addr) == 0;
    ::setenv("NOTIFY_SOCKET", path_.c_str(), 1);
  }
  ~FakeNotifySocket() {
    ::unsetenv("NOTIFY_SOCKET");
    ::close(fd_);
    ::unlink(path_.c_str());
  }
  [[nodiscard]] bool bound() const { return bound_; }
  std::string receive() {
    char buf[512];
    timeval tv{1, 0};
    ::setsockopt(fd_, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
    const ssize_t n = ::recv(fd_, buf, sizeof buf, 0);
    return n > 0 ? std::string(buf, static_cast<std::size_t>(n)) : std::string();
  }

 private:
  std::string path_;
  int fd_ = -1;
  bool bound_ = false;
};

}  // namespace

TEST(SystemdNotifier, SendsReadyStatusWatchdogStopping) {
  FakeNotifySocket manager;
  ASSERT_TRUE(manager.bound());
  snbv::SystemdNotifier notifier;
  notifier.ready();
  EXPECT_EQ(manager.receive(), "READY=1");
  notifier.status("mode search, target person (1/1)");
  EXPECT_EQ(manager.receive(), "STATUS=mode search, target person (1/1)");
  notifier.status("two\nlines");
  EXPECT_EQ(manager.receive(), "STATUS=two lines");
  notifier.watchdog();
  EXPECT_EQ(manager.receive(), "WATCHDOG=1");
  notifier.stopping();
  EXPECT_EQ(manager.receive(), "STOPPING=1");
  EXPECT_EQ(notifier.failures(), 0u);
}

TEST(SystemdNotifier, WatchdogIntervalFromEnvironment) {
  ::setenv("WATCHDOG_USEC", "2000000", 1);
  ::setenv("WATCHDOG_PID", std::to_string(::getpid()).c_str(), 1);
  EXPECT_EQ(snbv::SystemdNotifier::watchdogInterval(), std::chrono::seconds(2));
  ::unsetenv("WATCHDOG_USEC");
  ::unsetenv("WATCHDOG_PID");
  EXPECT_EQ(snbv::SystemdNotifier::watchdogInterval(), snbv::Duration::zero());
}

TEST(SystemdNotifier, WithoutAManagerIsANoOp) {
  ::unsetenv("NOTIFY_SOCKET");
  snbv::SystemdNotifier notifier;
  notifier.ready();
  EXPECT_EQ(notifier.failures(), 0u);
}
