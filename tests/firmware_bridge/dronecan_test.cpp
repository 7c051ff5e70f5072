// DroneCAN transport: the known answers of CAN.md, round trips, every drop reason, and
// random/mutated frames (must never crash or read out of bounds: run under ASan).
#include "snbv/firmware_bridge/dronecan.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <random>
#include <vector>

#include "fuzz/decode_any.hpp"
#include "snbv/firmware_bridge/crc.hpp"
#include "snbv/firmware_bridge/dronecan_types.hpp"
#include "snbv/testing/allocation_counter.hpp"

namespace snbv::dronecan {
namespace {

using std::chrono::milliseconds;

std::vector<std::uint8_t> bytes(const CanFrame& f) {
  return {f.data.begin(), f.data.begin() + f.len};
}

TEST(Crc, CheckValues) {
  const char* check = "123456789";
  const auto* p = reinterpret_cast<const std::uint8_t*>(check);
  EXPECT_EQ(crc16CcittFalse(p, 9), 0x29B1);
  EXPECT_EQ(crc16Mcrf4xx(p, 9), 0x6F91);  // CRC catalogue check value of CRC-16/MCRF4XX
}

TEST(DroneCan, NodeStatusKnownAnswer) {
  NodeStatus ns;
  ns.uptime_sec = 1234;
  ns.vendor_specific_status_code = 0xBEEF;
  std::uint8_t payload[NodeStatus::kMaxSize];
  const std::size_t n = encode(ns, payload, sizeof payload);
  ASSERT_EQ(n, 7u);
  TransferMeta meta{TransferKind::kMessage, 20, NodeStatus::kTypeId, 42, 0, 3, 0};
  CanFrame frames[2];
  ASSERT_EQ(encodeTransfer(meta, NodeStatus::kSignature, payload, n, frames, 2), 1u);
  EXPECT_EQ(frames[0].id, 0x1401552Au);
  EXPECT_TRUE(frames[0].extended());
  EXPECT_EQ(bytes(frames[0]), (std::vector<std::uint8_t>{0xd2, 0x04, 0x00, 0x00, 0x00, 0xef, 0xbe, 0xc3}));

  NodeStatus back;
  ASSERT_TRUE(decode(frames[0].data.data(), 7, back));
  EXPECT_EQ(back.uptime_sec, 1234u);
  EXPECT_EQ(back.vendor_specific_status_code, 0xBEEF);
  EXPECT_EQ(back.health, NodeStatus::kOk);
}

TEST(DroneCan, TargettedKnownAnswer) {
  Targetted t;
  t.protocol = Targetted::kProtocolMavlink2;
  t.target_node = 10;
  t.serial_id = -1;
  t.buffer_len = 12;
  for (std::uint8_t i = 0; i < 12; ++i) t.buffer[i] = i;
  std::uint8_t payload[Targetted::kMaxSize];
  const std::size_t n = encode(t, payload, sizeof payload);
  ASSERT_EQ(n, 18u);
  EXPECT_EQ(dronecanTransferCrc(Targetted::kSignature, payload, n), 0x0818);

  TransferMeta meta{TransferKind::kMessage, 24, Targetted::kTypeId, 42, 0, 7, 0};
  CanFrame frames[4];
  ASSERT_EQ(encodeTransfer(meta, Targetted::kSignature, payload, n, frames, 4), 3u);
  for (const CanFrame& f : frames) (void)f;
  EXPECT_EQ(frames[0].id, 0x180BB92Au);
  EXPECT_EQ(frames[1].id, 0x180BB92Au);
  EXPECT_EQ(bytes(frames[0]), (std::vector<std::uint8_t>{0x18, 0x08, 0x01, 0x15, 0xf0, 0x00, 0x00, 0x87}));
  EXPECT_EQ(bytes(frames[1]), (std::vector<std::uint8_t>{0x00, 0x00, 0x01, 0x02, 0x03, 0x04, 0x05, 0x27}));
  EXPECT_EQ(bytes(frames[2]), (std::vector<std::uint8_t>{0x06, 0x07, 0x08, 0x09, 0x0a, 0x0b, 0x47}));

  // And back through the reassembler, as node 10 would receive it.
  std::size_t count = 0;
  const TypeEntry* types = linkTypes(count);
  Reassembler rx(10, types, count);
  Transfer tr;
  EXPECT_EQ(rx.accept(frames[0], tr), Reassembler::Outcome::kPending);
  EXPECT_EQ(rx.accept(frames[1], tr), Reassembler::Outcome::kPending);
  ASSERT_EQ(rx.accept(frames[2], tr), Reassembler::Outcome::kComplete);
  EXPECT_EQ(tr.meta.source, 42);
  EXPECT_EQ(tr.meta.transfer_id, 7);
  EXPECT_EQ(tr.meta.priority, 24);
  Targetted back;
  ASSERT_TRUE(decode(tr.payload, tr.size, back));
  EXPECT_EQ(back.target_node, 10);
  EXPECT_EQ(back.serial_id, -1);
  EXPECT_EQ(back.buffer_len, 12);
  EXPECT_EQ(std::memcmp(back.buffer.data(), t.buffer.data(), 12), 0);
}

TEST(DroneCan, FrameIdsRoundTrip) {
  const std::uint32_t svc = serviceFrameId(30, 1, true, 42, 10);
  TransferMeta m = parseFrameId(svc);
  EXPECT_EQ(m.kind, TransferKind::kRequest);
  EXPECT_EQ(m.type_id, 1);
  EXPECT_EQ(m.destination, 42);
  EXPECT_EQ(m.source, 10);
  EXPECT_EQ(m.priority, 30);
  EXPECT_EQ(frameIdFor(m), svc);
  EXPECT_EQ(parseFrameId(serviceFrameId(30, 1, false, 42, 10)).kind, TransferKind::kResponse);

  const std::uint32_t anon = anonymousFrameId(31, 0x1234, 341);
  m = parseFrameId(anon);
  EXPECT_EQ(m.kind, TransferKind::kAnonymous);
  EXPECT_EQ(m.discriminator, 0x1234);
  EXPECT_EQ(m.type_id, 341 & 3);
  EXPECT_EQ(m.source, 0);
  EXPECT_EQ(frameIdFor(m), anon);

  // Exhaustive over node ids and priorities for messages.
  for (std::uint8_t prio = 0; prio < 32; ++prio) {
    for (std::uint8_t node = 1; node <= 127; ++node) {
      const auto pm = parseFrameId(messageFrameId(prio, 3001, node));
      ASSERT_EQ(pm.kind, TransferKind::kMessage);
      ASSERT_EQ(pm.source, node);
      ASSERT_EQ(pm.priority, prio);
      ASSERT_EQ(pm.type_id, 3001);
    }
  }
  for (std::uint8_t b = 0;; ++b) {  // tail bytes: exhaustive
    const Tail t = parseTail(b);
    ASSERT_EQ(tailByte(t.start, t.end, t.toggle, t.transfer_id), b);
    if (b == 255) break;
  }
}

TEST(DroneCan, BitPackingRoundTripRandom) {
  std::mt19937_64 rng(7);
  for (int iter = 0; iter < 2000; ++iter) {
    std::uint8_t buf[64];
    BitWriter w(buf, sizeof buf);
    std::vector<std::pair<std::uint64_t, unsigned>> fields;
    unsigned total = 0;
    while (true) {
      const unsigned bits = 1 + static_cast<unsigned>(rng() % 64);
      if (total + bits > 64 * 8) break;
      const std::uint64_t v = bits == 64 ? rng() : (rng() & ((std::uint64_t{1} << bits) - 1));
      w.put(v, bits);
      fields.emplace_back(v, bits);
      total += bits;
    }
    ASSERT_TRUE(w.ok());
    BitReader r(buf, w.byteCount());
    for (auto [v, bits] : fields) ASSERT_EQ(r.get(bits), v) << bits;
    ASSERT_TRUE(r.ok());
  }
}

TEST(DroneCan, GetNodeInfoRoundTrip) {
  GetNodeInfoResponse m;
  m.status.uptime_sec = 99;
  m.status.health = NodeStatus::kWarning;
  m.software.major = 1;
  m.software.minor = 2;
  m.software.optional_field_flags = 1;
  m.software.vcs_commit = 0xDEADBEEF;
  m.hardware.unique_id[0] = 0xAA;
  m.hardware.unique_id[15] = 0x55;
  m.hardware.coa_len = 3;
  m.hardware.coa = {1, 2, 3};
  const char name[] = "org.snbv.companion";
  m.name_len = sizeof name - 1;
  std::memcpy(m.name.data(), name, m.name_len);
  for (bool tao : {true, false}) {
    std::uint8_t buf[GetNodeInfoResponse::kMaxSize];
    const std::size_t n = encode(m, buf, sizeof buf, tao);
    ASSERT_EQ(n, 7 + 15 + 2 + 16 + 1 + 3 + m.name_len + (tao ? 0 : 1));
    GetNodeInfoResponse back;
    ASSERT_TRUE(decode(buf, n, back, tao));
    EXPECT_EQ(back.status.health, NodeStatus::kWarning);
    EXPECT_EQ(back.software.vcs_commit, 0xDEADBEEFu);
    EXPECT_EQ(back.hardware.unique_id[15], 0x55);
    EXPECT_EQ(back.hardware.coa_len, 3);
    ASSERT_EQ(back.name_len, m.name_len);
    EXPECT_EQ(std::string(back.name.data(), back.name_len), name);
    EXPECT_FALSE(decode(buf, 10, back, tao));  // truncated
  }
}

struct Fixture : ::testing::Test {
  std::size_t count = 0;
  const TypeEntry* types = linkTypes(count);
  Reassembler rx{10, types, count};
  TimePoint t0{std::chrono::seconds(100)};

  std::vector<CanFrame> tunnel(std::uint8_t tid, std::uint8_t n_bytes, std::uint8_t source = 42) {
    Targetted t;
    t.target_node = 10;
    t.buffer_len = n_bytes;
    for (std::uint8_t i = 0; i < n_bytes; ++i) t.buffer[i] = static_cast<std::uint8_t>(i * 3 + tid);
    std::uint8_t payload[Targetted::kMaxSize];
    const std::size_t n = encode(t, payload, sizeof payload);
    std::vector<CanFrame> f(framesForPayload(n));
    TransferMeta meta{TransferKind::kMessage, 24, Targetted::kTypeId, source, 0, tid, 0};
    EXPECT_EQ(encodeTransfer(meta, Targetted::kSignature, payload, n, f.data(), f.size()), f.size());
    for (auto& fr : f) fr.stamp = t0;
    return f;
  }
  int feed(const std::vector<CanFrame>& frames, Duration dt = Duration::zero()) {
    int complete = 0;
    for (CanFrame f : frames) {
      f.stamp += dt;
      Transfer tr;
      if (rx.accept(f, tr) == Reassembler::Outcome::kComplete) ++complete;
    }
    return complete;
  }
};

TEST_F(Fixture, DuplicateTransferAndFramesAreDroppedAndCounted) {
  auto a = tunnel(1, 30);
  EXPECT_EQ(feed(a), 1);
  EXPECT_EQ(feed(a), 0);  // the whole transfer again
  EXPECT_GE(rx.stats().duplicate, 1u);
  auto b = tunnel(2, 30);
  std::vector<CanFrame> dup{b[0], b[1], b[1], b[2], b[3], b[4]};  // a repeated middle frame
  ASSERT_EQ(b.size(), 6u);
  dup.push_back(b[5]);
  EXPECT_EQ(feed(dup), 1);  // the duplicate frame is dropped, the transfer still completes
  EXPECT_EQ(rx.stats().wrong_toggle, 1u);
}

TEST_F(Fixture, ReorderedFramesNeverDeliverWrongData) {
  auto a = tunnel(3, 30);
  std::swap(a[1], a[2]);
  EXPECT_EQ(feed(a), 0);
  EXPECT_GE(rx.stats().wrong_toggle, 1u);
  // Two swapped frames with the same toggle parity: only the CRC can catch it.
  auto b = tunnel(4, 40);
  std::swap(b[1], b[3]);
  const auto crc_before = rx.stats().crc_mismatch;
  EXPECT_EQ(feed(b), 0);
  EXPECT_EQ(rx.stats().crc_mismatch, crc_before + 1);
}

TEST_F(Fixture, OutOfOrderTransferIdsAreRejectedThenResynchronised) {
  EXPECT_EQ(feed(tunnel(10, 5)), 1);
  EXPECT_EQ(feed(tunnel(9, 5)), 0);  // older
  EXPECT_EQ(rx.stats().out_of_order, 1u);
  EXPECT_EQ(feed(tunnel(11, 5)), 1);
  // A peer that restarted its counter: after kResyncAfter attempts it is accepted again.
  int got = 0;
  for (std::uint8_t i = 0; i < Reassembler::kResyncAfter; ++i)
    got += feed(tunnel(static_cast<std::uint8_t>(i), 5));
  EXPECT_EQ(got, 1);
  EXPECT_EQ(rx.stats().resync, 1u);
}

TEST_F(Fixture, SessionTimesOutAfterTwoSeconds) {
  auto a = tunnel(5, 30);
  EXPECT_EQ(feed({a[0], a[1]}), 0);
  EXPECT_EQ(feed({a.begin() + 2, a.end()}, milliseconds(2100)), 0);  // rest arrives too late
  EXPECT_EQ(rx.stats().timed_out, 1u);
  EXPECT_GE(rx.stats().missed_start, 1u);
  // The same transfer id after the timeout is a new transfer, not a duplicate.
  EXPECT_EQ(feed(tunnel(5, 4), milliseconds(2200)), 1);
  EXPECT_EQ(feed(tunnel(5, 4), milliseconds(2300)), 0);  // but again within 2 s it is
  EXPECT_EQ(rx.stats().duplicate, 1u);
}

TEST_F(Fixture, TruncatedCorruptedAndForeignFramesAreCounted) {
  auto a = tunnel(6, 30);
  a[2].data[3] ^= 0x40;  // bit flip
  EXPECT_EQ(feed(a), 0);
  EXPECT_EQ(rx.stats().crc_mismatch, 1u);
  auto b = tunnel(7, 30);
  b[1].len = 5;  // truncated middle frame
  EXPECT_EQ(feed(b), 0);
  EXPECT_GE(rx.stats().malformed, 1u);

  CanFrame foreign;
  foreign.id = messageFrameId(16, 1030, 50);  // an ESC command: not ours
  foreign.len = 3;
  foreign.data[2] = tailByte(true, true, false, 0);
  Transfer tr;
  EXPECT_EQ(rx.accept(foreign, tr), Reassembler::Outcome::kDropped);
  EXPECT_EQ(rx.stats().unknown_type, 1u);
  CanFrame other_dest;
  other_dest.id = serviceFrameId(30, 1, true, 77, 42);
  other_dest.len = 1;
  other_dest.data[0] = tailByte(true, true, false, 0);
  EXPECT_EQ(rx.accept(other_dest, tr), Reassembler::Outcome::kDropped);
  EXPECT_EQ(rx.stats().not_for_us, 1u);
  CanFrame std_frame;
  std_frame.flags = 0;
  std_frame.len = 1;
  EXPECT_EQ(rx.accept(std_frame, tr), Reassembler::Outcome::kDropped);
  EXPECT_EQ(rx.stats().not_extended, 1u);
  CanFrame empty;
  empty.id = messageFrameId(20, 341, 42);
  EXPECT_EQ(rx.accept(empty, tr), Reassembler::Outcome::kDropped);
  EXPECT_EQ(rx.stats().empty, 1u);
}

TEST_F(Fixture, NoAllocationPerFrame) {
  auto warm = tunnel(0, 60);
  feed(warm);
  std::vector<std::vector<CanFrame>> transfers;
  for (std::uint8_t i = 1; i < 20; ++i) transfers.push_back(tunnel(i, static_cast<std::uint8_t>(i * 6)));
  int complete = 0;
  std::uint8_t payload[Targetted::kMaxSize];
  CanFrame out[32];
  testing::AllocationCounter heap;
  for (const auto& t : transfers) complete += feed(t);
  Targetted msg;
  msg.buffer_len = 100;
  const std::size_t n = encode(msg, payload, sizeof payload);
  const std::size_t frames = encodeTransfer({}, Targetted::kSignature, payload, n, out, 32);
  const auto allocations = heap.count();
  EXPECT_EQ(allocations, 0u);
  EXPECT_EQ(complete, 19);
  EXPECT_EQ(frames, 0u);  // source 0 for a non-anonymous message: refused
}

TEST(DroneCanFuzz, RandomAndMutatedFramesNeverCrash) {
  std::size_t count = 0;
  const TypeEntry* types = linkTypes(count);
  Reassembler rx(10, types, count);
  std::mt19937 rng(1234);
  // Valid traffic to mutate.
  std::vector<CanFrame> corpus;
  for (std::uint8_t tid = 0; tid < 8; ++tid) {
    Targetted t;
    t.target_node = 10;
    t.buffer_len = static_cast<std::uint8_t>(tid * 15);
    std::uint8_t payload[Targetted::kMaxSize];
    const std::size_t n = encode(t, payload, sizeof payload);
    CanFrame f[32];
    const std::size_t k = encodeTransfer({TransferKind::kMessage, 24, Targetted::kTypeId, 42, 0, tid, 0},
                                         Targetted::kSignature, payload, n, f, 32);
    corpus.insert(corpus.end(), f, f + k);
  }
  TimePoint now{};
  std::uint64_t complete = 0;
  for (int iter = 0; iter < 200000; ++iter) {
    CanFrame f = corpus[rng() % corpus.size()];
    switch (rng() % 4) {
      case 0:  // fully random
        f.id = rng() & kCanExtIdMask;
        f.len = static_cast<std::uint8_t>(rng() % 80);  // also impossible lengths
        for (auto& b : f.data) b = static_cast<std::uint8_t>(rng());
        f.flags = static_cast<std::uint8_t>(rng() & 0x1F);
        break;
      case 1: f.data[rng() % 8] ^= static_cast<std::uint8_t>(1u << (rng() % 8)); break;
      case 2: f.len = static_cast<std::uint8_t>(rng() % 9); break;
      default: break;  // valid frame, random order
    }
    now += milliseconds(rng() % 50);
    f.stamp = now;
    Transfer tr;
    if (rx.accept(f, tr) == Reassembler::Outcome::kComplete) {
      ++complete;
      ASSERT_LE(tr.size, Reassembler::kMaxPayload);
      (void)test_support::decodeAny(tr);
    }
  }
  EXPECT_EQ(rx.stats().frames, 200000u);
  EXPECT_GT(complete, 0u);
  EXPECT_GT(rx.stats().dropped(), 0u);
}

}  // namespace
}  // namespace snbv::dronecan
