// libFuzzer target: the receive path the UART and UDP transports share. The input is a
// sequence of reads (or datagrams): one length byte, then that many bytes, each delivered
// by a transport double to an AutopilotLink (first byte: ArduPilot or PX4 profile), whose
// stream parser resynchronises and whose handlers (HEARTBEAT modes, streams, ACKs, state
// changes, setpoint gating) act on every frame it accepts; time moves 10 ms per read.
// Every setpoint the link sends back must be finite and well framed.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>

#include "snbv/common/clock.hpp"
#include "snbv/firmware_bridge/autopilot_link.hpp"
#include "snbv/firmware_bridge/link_transport.hpp"
#include "snbv/firmware_bridge/mavlink.hpp"

namespace {

class FuzzStream final : public snbv::LinkTransport {
 public:
  const std::uint8_t* data = nullptr;
  std::size_t size = 0;
  snbv::mavlink::Parser sent;  // what the link writes must always parse as whole frames

  snbv::Status sendFrame(const std::uint8_t* frame, std::size_t n) noexcept override {
    sent.push(frame, n);
    snbv::mavlink::Frame f;
    std::size_t frames = 0;
    while (sent.poll(f)) {
      ++frames;
      snbv::mavlink::SetPositionTargetLocalNed sp;
      if (unpack(f, sp) && !(std::isfinite(sp.x) && std::isfinite(sp.y) && std::isfinite(sp.z))) std::abort();
    }
    if (frames != 1 || sent.buffered() != 0) std::abort();
    return snbv::Status::ok();
  }
  void poll(snbv::TransportEvents& events, snbv::TimePoint now) noexcept override {
    if (size == 0) return;
    const std::size_t n = std::min<std::size_t>(data[0], size - 1);
    events.onMavlinkBytes(data + 1, n, now);
    data += 1 + n;
    size -= 1 + n;
  }
  [[nodiscard]] snbv::TransportStats stats() const noexcept override { return {}; }
  [[nodiscard]] const char* name() const noexcept override { return "fuzz"; }
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  snbv::LinkConfig config;
  config.transport = snbv::LinkTransportKind::kUdp;
  config.autopilot = (data[0] & 1) != 0 ? snbv::AutopilotKind::kPx4 : snbv::AutopilotKind::kArduPilot;
  snbv::ManualClock clock{snbv::TimePoint{std::chrono::seconds(10)}};
  FuzzStream stream;
  stream.data = data + 1;
  stream.size = size - 1;
  snbv::AutopilotLink link(config, stream, clock);
  snbv::Setpoint goal;
  goal.p_W = {1.0, 2.0, 3.0};
  while (stream.size > 0) {
    link.spinOnce();
    (void)link.setSetpoint(goal);
    if (link.state() == snbv::LinkState::kHolding) link.resumeAfterRecovery();
    clock.advance(std::chrono::milliseconds(10));
  }
  link.spinOnce();
  return 0;
}
