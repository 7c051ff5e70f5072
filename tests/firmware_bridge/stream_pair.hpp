#pragma once
// Byte-stream transports joined back to back on this machine: a pty pair (posix_openpt;
// the companion opens the slave by path like a UART, the autopilot end adopts the master)
// and two UDP sockets on 127.0.0.1 (the autopilot sends to the companion's port, the
// companion learns the autopilot's address from its first datagram, mavlink-router style).
#include <fcntl.h>
#include <stdlib.h>
#include <termios.h>
#include <unistd.h>

#include <memory>
#include <string>

#include "snbv/firmware_bridge/link_transport.hpp"
#include "snbv/firmware_bridge/serial_transport.hpp"
#include "snbv/firmware_bridge/udp_transport.hpp"

namespace snbv::testing {

struct PtyPair {
  PtyPair() {
    master = ::posix_openpt(O_RDWR | O_NOCTTY);
    if (master < 0 || ::grantpt(master) != 0 || ::unlockpt(master) != 0) return;
    ::fcntl(master, F_SETFL, ::fcntl(master, F_GETFL) | O_NONBLOCK);  // a test never blocks on it
    termios t{};  // the master has a line discipline of its own: raw too (canonical mode drops bytes)
    if (::tcgetattr(master, &t) == 0) {
      ::cfmakeraw(&t);
      ::tcsetattr(master, TCSANOW, &t);
    }
    const char* name = ::ptsname(master);
    if (name != nullptr) slave_path = name;
  }
  ~PtyPair() {
    if (master >= 0 && !master_adopted) ::close(master);
  }
  PtyPair(const PtyPair&) = delete;
  PtyPair& operator=(const PtyPair&) = delete;
  [[nodiscard]] bool ok() const { return master >= 0 && !slave_path.empty(); }
  int master = -1;
  bool master_adopted = false;
  std::string slave_path;
};

/// The companion's SerialTransport on the slave and the autopilot's on the master.
struct SerialPair {
  explicit SerialPair(int baud = 115200) {
    if (!pty.ok()) return;
    SerialOptions o;
    o.device = pty.slave_path;
    o.baud = baud;
    companion = std::make_unique<SerialTransport>(o);
    autopilot = std::make_unique<SerialTransport>(o);
    if (!companion->open().isOk()) return;
    if (!autopilot->adopt(pty.master).isOk()) return;
    pty.master_adopted = true;
    opened = true;
  }
  PtyPair pty;
  std::unique_ptr<SerialTransport> companion;
  std::unique_ptr<SerialTransport> autopilot;
  bool opened = false;
};

/// The companion listens on a free loopback port and learns its peer; the autopilot binds
/// another and sends to the companion's.
struct UdpPair {
  UdpPair() {
    UdpOptions c;
    c.bind = "127.0.0.1:0";
    companion = std::make_unique<UdpTransport>(c);
    if (!companion->open().isOk()) return;
    UdpOptions a;
    a.bind = "127.0.0.1:0";
    a.remote = "127.0.0.1:" + std::to_string(companion->localPort());
    autopilot = std::make_unique<UdpTransport>(a);
    opened = autopilot->open().isOk();
  }
  std::unique_ptr<UdpTransport> companion;
  std::unique_ptr<UdpTransport> autopilot;
  bool opened = false;
};

/// Collects what a transport delivers.
struct ByteSink final : TransportEvents {
  void onMavlinkBytes(const std::uint8_t* bytes, std::size_t size, TimePoint stamp) noexcept override {
    (void)stamp;
    data.append(reinterpret_cast<const char*>(bytes), size);
    ++calls;
  }
  std::string data;
  std::size_t calls = 0;
};

/// Polls `transport` into `sink` until it holds `bytes` bytes or 200 ms passed (a pty hands
/// bytes to the other end asynchronously, in the kernel's own time).
inline void pollFor(LinkTransport& transport, ByteSink& sink, std::size_t bytes, TimePoint now) {
  for (int i = 0; i < 200 && sink.data.size() < bytes; ++i) {
    transport.poll(sink, now);
    if (sink.data.size() < bytes) ::usleep(1000);
  }
}

}  // namespace snbv::testing
