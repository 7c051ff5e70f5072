// SystemdNotifier against a fake service manager: an AF_UNIX datagram socket named by
// NOTIFY_SOCKET, exactly what systemd provides to a Type=notify service.
#include "snbv/service/notifier.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <string>

#include "snbv/testing/notify_socket.hpp"

namespace {

// The fake manager's socket, named in NOTIFY_SOCKET for the notifier under test.
class FakeNotifySocket : public snbv::testing::NotifySocket {
 public:
  FakeNotifySocket()
      : NotifySocket(::testing::TempDir() + "/snbv-notify-" + std::to_string(::getpid()),
                     std::chrono::seconds(1)) {
    ::setenv("NOTIFY_SOCKET", path().c_str(), 1);
  }
  ~FakeNotifySocket() { ::unsetenv("NOTIFY_SOCKET"); }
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
