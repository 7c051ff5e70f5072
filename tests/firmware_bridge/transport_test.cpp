// Transports: the emulated bus (fan-out, user-space filters, exact kernel frame bytes,
// bounded ENOBUFS retry, no allocation per frame) and SocketCAN where the kernel has AF_CAN.
#include <gtest/gtest.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include <atomic>
#include <cstdio>
#include <cstring>
#include <memory>
#include <thread>

#include "snbv/firmware_bridge/emulated_bus.hpp"
#include "snbv/firmware_bridge/socketcan.hpp"
#include "snbv/testing/allocation_counter.hpp"
#include "temp_dir.hpp"

namespace snbv {
namespace {

CanFrame frame(std::uint32_t id, std::uint8_t len, std::uint8_t seed = 0) {
  CanFrame f;
  f.id = id;
  f.len = len;
  for (std::uint8_t i = 0; i < len; ++i) f.data[i] = static_cast<std::uint8_t>(seed + i);
  return f;
}

struct Bus : ::testing::Test {
  testing::TempDir dir;
  ManualClock clock{TimePoint{std::chrono::seconds(1)}};
  EmulatedBusHub hub{dir.file("hub")};
  EmulatedBusPort a{clock, dir.file("hub"), dir.file("a")};
  EmulatedBusPort b{clock, dir.file("hub"), dir.file("b")};
  EmulatedBusPort c{clock, dir.file("hub"), dir.file("c")};

  void SetUp() override {
    ASSERT_TRUE(dir.ok());
    ASSERT_TRUE(hub.open().isOk());
    for (auto* p : {&a, &b, &c}) {
      ASSERT_TRUE(p->open().isOk());
      p->setLockstepHub(&hub);
    }
    hub.pump();
    ASSERT_EQ(hub.peerCount(), 3u);
  }
};

TEST_F(Bus, FansOutToEveryOtherPeerWithExactBytes) {
  ASSERT_TRUE(a.send(frame(0x1401552A, 8, 1)).isOk());
  CanFrame got;
  ASSERT_TRUE(b.receive(got));
  EXPECT_EQ(got.id, 0x1401552Au);
  EXPECT_TRUE(got.extended());
  EXPECT_EQ(got.len, 8);
  EXPECT_EQ(got.data[7], 8);
  EXPECT_EQ(got.stamp, clock.now());
  ASSERT_TRUE(c.receive(got));
  EXPECT_FALSE(a.receive(got));  // never echoed to the sender
  EXPECT_FALSE(b.receive(got));
  EXPECT_EQ(hub.stats().forwarded, 2u);
}

TEST_F(Bus, RawDatagramIsTheKernelCanFrame) {
  // A peer that speaks raw datagrams: what it gets is struct can_frame, byte for byte.
  const std::string raw_path = dir.file("raw");
  const int fd = ::socket(AF_UNIX, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  ASSERT_GE(fd, 0);
  sockaddr_un me{};
  me.sun_family = AF_UNIX;
  std::strcpy(me.sun_path, raw_path.c_str());
  ASSERT_EQ(::bind(fd, reinterpret_cast<sockaddr*>(&me), sizeof me), 0);
  sockaddr_un hub_addr{};
  hub_addr.sun_family = AF_UNIX;
  std::strcpy(hub_addr.sun_path, dir.file("hub").c_str());
  ASSERT_EQ(::connect(fd, reinterpret_cast<sockaddr*>(&hub_addr), sizeof hub_addr), 0);
  ASSERT_EQ(::send(fd, nullptr, 0, 0), 0);
  hub.pump();
  ASSERT_TRUE(a.send(frame(0x180BB92A, 3, 0x10)).isOk());
  hub.pump();
  std::uint8_t buf[100];
  const ssize_t n = ::recv(fd, buf, sizeof buf, MSG_DONTWAIT);
  ASSERT_EQ(n, 16);
  std::uint32_t can_id;
  std::memcpy(&can_id, buf, 4);
  EXPECT_EQ(can_id, 0x180BB92Au | 0x80000000u);  // CAN_EFF_FLAG
  EXPECT_EQ(buf[4], 3);
  EXPECT_EQ(buf[8], 0x10);
  EXPECT_EQ(buf[10], 0x12);
  EXPECT_EQ(buf[11], 0);
  // And garbage from it is counted by the hub, never forwarded.
  ASSERT_EQ(::send(fd, buf, 5, 0), 5);
  hub.pump();
  EXPECT_EQ(hub.stats().malformed, 1u);
  ::close(fd);
  CanFrame got;
  EXPECT_TRUE(b.receive(got));
  EXPECT_FALSE(b.receive(got));
}

TEST_F(Bus, UserSpaceFiltersUseSocketCanSemantics) {
  const CanFilter only_node10[] = {{0x0Au | CanFilter::kEffFlag, 0x7Fu | CanFilter::kEffFlag}};
  ASSERT_TRUE(b.setFilters(only_node10, 1).isOk());
  ASSERT_TRUE(a.send(frame(0x1401552A, 1)).isOk());  // from node 42: filtered
  ASSERT_TRUE(a.send(frame(0x1401550A, 1)).isOk());  // from node 10: passes
  CanFrame std_id = frame(0x0A, 1);
  std_id.flags = 0;  // 11-bit frame with the same low bits: EFF bit in the mask rejects it
  ASSERT_TRUE(a.send(std_id).isOk());
  CanFrame got;
  ASSERT_TRUE(b.receive(got));
  EXPECT_EQ(got.id, 0x1401550Au);
  EXPECT_FALSE(b.receive(got));
  EXPECT_EQ(b.stats().rx_filtered, 2u);
  int at_c = 0;
  while (c.receive(got)) ++at_c;
  EXPECT_EQ(at_c, 3);
}

TEST_F(Bus, BusyHubIsRetriedWithinTheDeadlineThenDropped) {
  // Without the lockstep pump the hub's queue (max_dgram_qlen) fills: frames wait in the
  // TX ring and are retried; past tx_retry_timeout they are dropped and counted.
  EmulatedBusPort slow{clock, dir.file("hub"), dir.file("slow")};
  ASSERT_TRUE(slow.open().isOk());
  hub.pump();
  for (int i = 0; i < 100; ++i)
    ASSERT_TRUE(slow.send(frame(0x100 + static_cast<std::uint32_t>(i), 8)).isOk());
  const BusStats s1 = slow.stats();
  EXPECT_GT(s1.tx_busy, 0u);
  EXPECT_LT(s1.tx_frames, 100u);
  hub.pump();  // room again: the retry succeeds
  slow.flush();
  EXPECT_GT(slow.stats().tx_frames, s1.tx_frames);
  clock.advance(std::chrono::milliseconds(50));  // past the 10 ms retry budget
  slow.flush();
  const BusStats s2 = slow.stats();
  EXPECT_GT(s2.tx_dropped_timeout, 0u);
  EXPECT_EQ(s2.tx_frames + s2.tx_dropped_timeout, 100u);
}

TEST_F(Bus, FdFramesNeedFdPorts) {
  EmulatedBusOptions fd_opts;
  fd_opts.fd = true;
  EmulatedBusPort fd1{clock, dir.file("hub"), dir.file("fd1"), fd_opts};
  EmulatedBusPort fd2{clock, dir.file("hub"), dir.file("fd2"), fd_opts};
  ASSERT_TRUE(fd1.open().isOk());
  ASSERT_TRUE(fd2.open().isOk());
  fd1.setLockstepHub(&hub);
  fd2.setLockstepHub(&hub);
  hub.pump();
  CanFrame big = frame(0x123456, 64, 3);
  big.flags |= CanFrame::kFd | CanFrame::kBrs;
  ASSERT_TRUE(fd1.send(big).isOk());
  CanFrame got;
  ASSERT_TRUE(fd2.receive(got));
  EXPECT_TRUE(got.fd());
  EXPECT_EQ(got.len, 64);
  EXPECT_EQ(got.data[63], 66);
  EXPECT_FALSE(a.receive(got));  // a classic port counts the FD frame as malformed
  EXPECT_EQ(a.stats().rx_malformed, 1u);
  (void)a.send(big);  // queued, but a classic port cannot write it: counted
  EXPECT_EQ(a.stats().tx_errors, 1u);
}

TEST_F(Bus, NoAllocationPerFrame) {
  CanFrame got;
  for (int i = 0; i < 20; ++i) {
    ASSERT_TRUE(a.send(frame(0x10, 8)).isOk());
    while (b.receive(got)) {
    }
    while (c.receive(got)) {
    }
  }
  testing::AllocationCounter heap;
  int received = 0;
  for (int i = 0; i < 500; ++i) {
    (void)a.send(frame(static_cast<std::uint32_t>(i), 8));
    while (b.receive(got)) ++received;
    while (c.receive(got)) {
    }
  }
  const auto allocations = heap.count();
  EXPECT_EQ(allocations, 0u);
  EXPECT_EQ(received, 500);
}

/// The hub on its own thread (real clock) and two ports a, b on it.
struct EmulatedBusThread : ::testing::Test {
  testing::TempDir dir;
  SteadyClock clock;
  EmulatedBusHub hub{dir.file("hub")};
  EmulatedBusPort a{clock, dir.file("hub"), dir.file("a")};
  EmulatedBusPort b{clock, dir.file("hub"), dir.file("b")};

  void SetUp() override {
    ASSERT_TRUE(hub.open().isOk());
    ASSERT_TRUE(hub.start().isOk());
    ASSERT_TRUE(a.open().isOk());
    ASSERT_TRUE(b.open().isOk());
  }
};

TEST_F(EmulatedBusThread, HubThreadForwardsBetweenPorts) {
  // b must be known to the hub before a sends: b's hello precedes a's frames in the
  // hub's queue, so this holds without waiting.
  ASSERT_TRUE(a.send(frame(0x42, 4)).isOk());
  CanFrame got;
  bool ok = false;
  for (int i = 0; i < 100 && !ok; ++i) {
    b.waitReadable(std::chrono::milliseconds(50));
    ok = b.receive(got);
  }
  hub.stop();
  ASSERT_TRUE(ok);
  EXPECT_EQ(got.id, 0x42u);
  EmulatedBusPort orphan(clock, dir.file("nohub"), dir.file("o"));
  EXPECT_EQ(orphan.open().code(), StatusCode::kUnavailable);
}

// The hub thread forwards while another thread reads its counters and peer count, and
// the ports send and receive from a third: race-free (run under ThreadSanitizer: the tsan
// preset), nothing lost.
TEST_F(EmulatedBusThread, CountersAreReadableWhileTheHubThreadRuns) {
  std::atomic<bool> done{false};
  std::atomic<std::uint64_t> reads{0};
  std::uint64_t last_forwarded = 0;
  bool monotonic = true;
  std::thread watcher([&] {
    while (!done.load()) {
      const HubStats s = hub.stats();
      monotonic = monotonic && s.forwarded >= last_forwarded && hub.peerCount() <= 2u;
      last_forwarded = s.forwarded;
      ++reads;
      std::this_thread::yield();
    }
  });
  constexpr int kFrames = 400;
  int received = 0;
  CanFrame got;
  int refused = 0;
  for (int i = 0; i < kFrames; ++i) {
    // A full hub queue refuses a frame (counted by the port): drain and send it again.
    for (int attempt = 0; attempt < 1000; ++attempt) {
      if (a.send(frame(0x100u + static_cast<std::uint32_t>(i % 64), 8)).isOk()) break;
      ++refused;
      b.waitReadable(std::chrono::milliseconds(1));
      while (b.receive(got)) ++received;
    }
    a.flush();
    while (b.receive(got)) ++received;
  }
  for (int i = 0; i < 200 && received < kFrames; ++i) {
    a.flush();  // what the TX ring still holds
    b.waitReadable(std::chrono::milliseconds(10));
    while (b.receive(got)) ++received;
  }
  // On a loaded machine the frames can all pass before the watcher first runs: let it read
  // at least once while the hub thread still runs.
  while (reads.load() == 0) std::this_thread::yield();
  done.store(true);
  watcher.join();
  hub.stop();
  // Every frame is accounted for: delivered, or dropped and counted where the queue was
  // full (the sender's retry deadline, the hub's copy to a full peer queue).
  const HubStats hs = hub.stats();
  const BusStats as = a.stats();
  std::printf(
      "hub thread: %d frames, %llu delivered, %llu dropped at the hub (peer queue full), %llu at the "
      "sender (deadline), %d sends refused and retried, %llu counter reads meanwhile\n",
      kFrames, static_cast<unsigned long long>(received), static_cast<unsigned long long>(hs.peer_full),
      static_cast<unsigned long long>(as.tx_dropped_timeout), refused,
      static_cast<unsigned long long>(reads.load()));
  EXPECT_EQ(static_cast<std::uint64_t>(received), hs.forwarded);
  EXPECT_EQ(hs.forwarded + hs.peer_full, hs.datagrams);
  EXPECT_EQ(hs.datagrams, as.tx_frames);
  EXPECT_EQ(as.tx_frames + as.tx_dropped_timeout + as.tx_errors, static_cast<std::uint64_t>(kFrames));
  EXPECT_EQ(as.tx_dropped_full, static_cast<std::uint64_t>(refused));  // ring full: refused, sent again
  EXPECT_GT(received, 0);
  EXPECT_EQ(hub.peerCount(), 2u);
  EXPECT_TRUE(monotonic);
  EXPECT_GT(reads.load(), 0u);
}

TEST(SocketCan, LoopbackOnVcan) {
  if (!SocketCanBus::kernelHasAfCan()) GTEST_SKIP() << "skipped: no AF_CAN";
  SteadyClock clock;
  SocketCanBus tx(clock, "vcan0");
  SocketCanBus rx(clock, "vcan0");
  if (tx.open().code() == StatusCode::kUnavailable) GTEST_SKIP() << "skipped: no vcan0 interface";
  ASSERT_TRUE(rx.open().isOk());
  const CanFilter f[] = {{0x1401552Au | CanFilter::kEffFlag, kCanExtIdMask | CanFilter::kEffFlag}};
  ASSERT_TRUE(rx.setFilters(f, 1).isOk());
  ASSERT_TRUE(tx.send(frame(0x12345, 8)).isOk());  // kernel-filtered
  ASSERT_TRUE(tx.send(frame(0x1401552A, 8, 9)).isOk());
  CanFrame got;
  bool ok = false;
  for (int i = 0; i < 20 && !ok; ++i) {
    rx.waitReadable(std::chrono::milliseconds(50));
    ok = rx.receive(got);
  }
  ASSERT_TRUE(ok);
  EXPECT_EQ(got.id, 0x1401552Au);
  EXPECT_EQ(got.data[0], 9);
  EXPECT_LE(got.stamp, clock.now());
  EXPECT_FALSE(rx.receive(got));
}

TEST(SocketCan, ReportsNoAfCanClearly) {
  SteadyClock clock;
  SocketCanBus bus(clock, "can-does-not-exist");
  const Status s = bus.open();
  EXPECT_FALSE(s.isOk());
  if (!SocketCanBus::kernelHasAfCan()) {
    EXPECT_EQ(s.code(), StatusCode::kUnavailable);
    EXPECT_EQ(s.message(), "no AF_CAN");
    GTEST_SKIP() << "skipped: no AF_CAN (open() reported it as above)";
  }
}

// Issue 16: the SIL world process (it runs the hub and the autopilot's port) restarts
// mid-stream. The onboard's port re-joins the new hub on its next send, counted, as a
// SocketCAN port carries on after its interface is down and up; frames flow both ways.
TEST(EmulatedBusRestart, PortRejoinsARestartedHubAndFramesFlowAgain) {
  testing::TempDir dir;
  ASSERT_TRUE(dir.ok());
  ManualClock clock{TimePoint{std::chrono::seconds(1)}};
  auto hub = std::make_unique<EmulatedBusHub>(dir.file("hub"));
  ASSERT_TRUE(hub->open().isOk());
  EmulatedBusPort onboard{clock, dir.file("hub"), dir.file("onboard")};
  auto world = std::make_unique<EmulatedBusPort>(clock, dir.file("hub"), dir.file("world"));
  ASSERT_TRUE(onboard.open().isOk());
  ASSERT_TRUE(world->open().isOk());
  onboard.setLockstepHub(hub.get());
  world->setLockstepHub(hub.get());
  hub->pump();
  CanFrame got;
  ASSERT_TRUE(onboard.send(frame(0x10, 8)).isOk());
  ASSERT_TRUE(world->receive(got));

  // The world process goes: its port and hub close (the hub's socket file with it).
  onboard.setLockstepHub(nullptr);
  world.reset();
  hub.reset();
  (void)onboard.send(frame(0x11, 8));  // into the void: dropped and counted, never blocks
  EXPECT_GE(onboard.stats().tx_errors, 1u);
  EXPECT_EQ(onboard.stats().reconnects, 0u);

  // A new world process: a new hub at the same path and its autopilot port.
  clock.advance(std::chrono::milliseconds(150));
  hub = std::make_unique<EmulatedBusHub>(dir.file("hub"));
  ASSERT_TRUE(hub->open().isOk());
  world = std::make_unique<EmulatedBusPort>(clock, dir.file("hub"), dir.file("world"));
  ASSERT_TRUE(world->open().isOk());
  onboard.setLockstepHub(hub.get());
  world->setLockstepHub(hub.get());
  int delivered = 0;
  for (std::uint32_t i = 0; i < 5; ++i) {
    ASSERT_TRUE(onboard.send(frame(0x20 + i, 8)).isOk());
    while (world->receive(got)) delivered += got.id >= 0x20 ? 1 : 0;
    clock.advance(std::chrono::milliseconds(20));
  }
  EXPECT_EQ(delivered, 5);  // the first send after the restart re-joined and went through
  EXPECT_EQ(onboard.stats().reconnects, 1u);
  ASSERT_TRUE(world->send(frame(0x30, 2)).isOk());
  ASSERT_TRUE(onboard.receive(got));
  EXPECT_EQ(got.id, 0x30u);
}

// A port that only listens finds the restarted hub by its socket file (another inode).
TEST(EmulatedBusRestart, ListeningPortRejoinsToo) {
  testing::TempDir dir;
  ASSERT_TRUE(dir.ok());
  ManualClock clock{TimePoint{std::chrono::seconds(1)}};
  auto hub = std::make_unique<EmulatedBusHub>(dir.file("hub"));
  ASSERT_TRUE(hub->open().isOk());
  EmulatedBusPort talker{clock, dir.file("hub"), dir.file("talker")};
  EmulatedBusPort listener{clock, dir.file("hub"), dir.file("listener")};
  ASSERT_TRUE(talker.open().isOk());
  ASSERT_TRUE(listener.open().isOk());
  hub.reset();  // the hub alone restarts; both ports stay
  hub = std::make_unique<EmulatedBusHub>(dir.file("hub"));
  ASSERT_TRUE(hub->open().isOk());
  talker.setLockstepHub(hub.get());
  listener.setLockstepHub(hub.get());
  CanFrame got;
  clock.advance(std::chrono::milliseconds(150));
  EXPECT_FALSE(listener.receive(got));  // looks at the hub path, re-joins
  EXPECT_EQ(listener.stats().reconnects, 1u);
  ASSERT_TRUE(talker.send(frame(0x40, 1)).isOk());
  ASSERT_TRUE(listener.receive(got));
  EXPECT_EQ(got.id, 0x40u);
  EXPECT_EQ(talker.stats().reconnects, 1u);
}

// One port per node: a second process binding the same port path is refused while the
// first lives; a port's stale socket file (its process died) is taken over.
TEST(EmulatedBusRestart, PortPathOfALivePortIsRefused) {
  testing::TempDir dir;
  ASSERT_TRUE(dir.ok());
  SteadyClock clock;
  EmulatedBusHub hub{dir.file("hub")};
  ASSERT_TRUE(hub.open().isOk());
  auto first = std::make_unique<EmulatedBusPort>(clock, dir.file("hub"), dir.file("node42"));
  ASSERT_TRUE(first->open().isOk());
  EmulatedBusPort second{clock, dir.file("hub"), dir.file("node42")};
  const Status s = second.open();
  EXPECT_EQ(s.code(), StatusCode::kUnavailable);
  EXPECT_NE(s.message().find("in use"), std::string_view::npos);
  first.reset();  // removes its own socket file
  EXPECT_TRUE(second.open().isOk());
}

}  // namespace
}  // namespace snbv
