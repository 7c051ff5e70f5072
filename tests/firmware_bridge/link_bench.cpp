// Cost of the link's codecs per setpoint and per frame (prints figures; not a CTest test).
#include <benchmark/benchmark.h>

#include "snbv/firmware_bridge/dronecan.hpp"
#include "snbv/firmware_bridge/dronecan_types.hpp"
#include "snbv/firmware_bridge/mavlink.hpp"
#include "snbv/firmware_bridge/ned.hpp"

namespace {
using namespace snbv;

// One setpoint: ENU→NED, MAVLink frame, tunnel payload, 11 CAN frames.
void BM_EncodeSetpoint(benchmark::State& state) {
  mavlink::Sender tx(1, 191);
  Setpoint sp;
  sp.p_W = {1, 2, 3};
  sp.v_W = {0.5, 0, 0};
  std::size_t frames = 0;
  for (auto _ : state) {
    std::uint8_t bytes[mavlink::kMaxFrame];
    const std::size_t n = tx.write(ned::toMavlink(sp, 1, 1), bytes, sizeof bytes);
    dronecan::Targetted t;
    t.target_node = 10;
    t.buffer_len = static_cast<std::uint8_t>(n);
    std::copy(bytes, bytes + n, t.buffer.begin());
    std::uint8_t payload[dronecan::Targetted::kMaxSize];
    const std::size_t pn = encode(t, payload, sizeof payload);
    CanFrame out[16];
    frames = dronecan::encodeTransfer({dronecan::TransferKind::kMessage, 24, 3001, 42, 0, 1, 0},
                                      dronecan::Targetted::kSignature, payload, pn, out, 16);
    benchmark::DoNotOptimize(out);
  }
  state.counters["frames"] = static_cast<double>(frames);
}
BENCHMARK(BM_EncodeSetpoint);

// The receiving side of the same: reassembly, tunnel decode, MAVLink parse, NED→ENU.
void BM_DecodeSetpoint(benchmark::State& state) {
  mavlink::Sender tx(1, 191);
  std::vector<std::vector<CanFrame>> transfers;
  for (std::uint8_t tid = 0; tid < 32; ++tid) {
    std::uint8_t bytes[mavlink::kMaxFrame];
    const std::size_t n = tx.write(ned::toMavlink(Setpoint{}, 1, 1), bytes, sizeof bytes);
    dronecan::Targetted t;
    t.target_node = 10;
    t.buffer_len = static_cast<std::uint8_t>(n);
    std::copy(bytes, bytes + n, t.buffer.begin());
    std::uint8_t payload[dronecan::Targetted::kMaxSize];
    const std::size_t pn = encode(t, payload, sizeof payload);
    std::vector<CanFrame> f(16);
    f.resize(dronecan::encodeTransfer({dronecan::TransferKind::kMessage, 24, 3001, 42, 0, tid, 0},
                                      dronecan::Targetted::kSignature, payload, pn, f.data(), f.size()));
    transfers.push_back(f);
  }
  std::size_t count = 0;
  const dronecan::TypeEntry* types = dronecan::linkTypes(count);
  dronecan::Reassembler rx(10, types, count);
  mavlink::Parser parser;
  std::size_t i = 0;
  TimePoint now{};
  std::uint64_t decoded = 0;
  for (auto _ : state) {
    now += std::chrono::milliseconds(50);
    for (CanFrame f : transfers[i++ % transfers.size()]) {
      f.stamp = now;
      dronecan::Transfer t;
      if (rx.accept(f, t) != dronecan::Reassembler::Outcome::kComplete) continue;
      dronecan::Targetted tg;
      if (!decode(t.payload, t.size, tg)) continue;
      parser.push(tg.buffer.data(), tg.buffer_len);
      mavlink::Frame mf;
      mavlink::SetPositionTargetLocalNed m;
      while (parser.poll(mf)) {
        if (unpack(mf, m)) {
          benchmark::DoNotOptimize(ned::fromMavlink(m));
          ++decoded;
        }
      }
    }
  }
  state.counters["decoded"] = static_cast<double>(decoded);
}
BENCHMARK(BM_DecodeSetpoint);

}  // namespace

BENCHMARK_MAIN();
