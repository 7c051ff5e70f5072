// libFuzzer target: arbitrary datagrams into the emulated CAN bus (emulated_bus.hpp), over
// real AF_UNIX sockets: to the hub (which decodes the size and forwards) and straight to
// a port (which decodes the kernel can_frame / canfd_frame layout with fromWire, filters
// and queues). Input: records of one header byte (bit 7: to the port, else to the hub;
// bits 0-6: length; 127 means 72, an FD frame) and that many bytes. Every frame a port
// hands out must be a frame the wire layout can carry, and must encode back to itself.
#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>

#include "snbv/common/clock.hpp"
#include "snbv/firmware_bridge/can_frame.hpp"
#include "snbv/firmware_bridge/emulated_bus.hpp"

namespace {

struct Fixture {
  snbv::SteadyClock clock;
  std::string dir;
  std::unique_ptr<snbv::EmulatedBusHub> hub;
  std::unique_ptr<snbv::EmulatedBusPort> port;
  int sender = -1;  // a bound datagram socket, as another node
  sockaddr_un hub_addr{};
  sockaddr_un port_addr{};
};

sockaddr_un address(const std::string& path) {
  sockaddr_un a{};
  a.sun_family = AF_UNIX;
  std::memcpy(a.sun_path, path.c_str(), path.size() + 1);
  return a;
}

Fixture& fixture() {
  static Fixture* f = [] {
    auto* x = new Fixture;
    char templ[] = "/tmp/snbv_fuzz_bus_XXXXXX";
    if (::mkdtemp(templ) == nullptr) std::abort();
    x->dir = templ;
    x->hub = std::make_unique<snbv::EmulatedBusHub>(x->dir + "/hub");
    snbv::EmulatedBusOptions options;
    options.fd = true;
    x->port = std::make_unique<snbv::EmulatedBusPort>(x->clock, x->dir + "/hub", x->dir + "/port", options);
    if (!x->hub->open() || !x->port->open()) std::abort();
    x->port->setLockstepHub(x->hub.get());
    x->sender = ::socket(AF_UNIX, SOCK_DGRAM | SOCK_CLOEXEC | SOCK_NONBLOCK, 0);
    const sockaddr_un self = address(x->dir + "/sender");
    if (x->sender < 0 || ::bind(x->sender, reinterpret_cast<const sockaddr*>(&self), sizeof self) != 0)
      std::abort();
    x->hub_addr = address(x->dir + "/hub");
    x->port_addr = address(x->dir + "/port");
    return x;
  }();
  return *f;
}

void drain(Fixture& f) {
  snbv::CanFrame frame;
  while (f.port->receive(frame)) {
    const std::size_t max_len = frame.fd() ? snbv::kCanFdMaxLen : snbv::kCanClassicMaxLen;
    if (frame.len > max_len || frame.id > snbv::kCanExtIdMask || (!frame.extended() && frame.id > 0x7FFu)) {
      std::fprintf(stderr, "the port handed out an impossible frame (id %x len %u)\n", frame.id, frame.len);
      std::abort();
    }
    std::uint8_t wire[snbv::kWireFdSize];
    const std::size_t n = snbv::toWire(frame, wire);
    snbv::CanFrame back;
    if (!snbv::fromWire(wire, n, back) || back.id != frame.id || back.len != frame.len ||
        back.flags != frame.flags || std::memcmp(back.data.data(), frame.data.data(), frame.len) != 0) {
      std::fprintf(stderr, "a received frame does not encode back to itself\n");
      std::abort();
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  Fixture& f = fixture();
  std::size_t at = 0;
  int sent = 0;
  while (at < size) {
    const std::uint8_t head = data[at++];
    std::size_t len = head & 0x7Fu;
    if (len == 0x7F) len = snbv::kWireFdSize;
    if (len > size - at) len = size - at;
    const sockaddr_un& to = (head & 0x80u) != 0 ? f.port_addr : f.hub_addr;
    (void)::sendto(f.sender, data + at, len, 0, reinterpret_cast<const sockaddr*>(&to), sizeof to);
    at += len;
    // The sockets queue a bounded number of datagrams: read as they go.
    if (++sent % 32 == 0) drain(f);
  }
  drain(f);
  return 0;
}
