// A writer floods camera frames as fast as it can while a reader loop keeps a 20 ms
// period: each poll takes a bounded number of samples, so the loop's cycle time stays
// bounded however fast the writer goes; what the KEEP_LAST queues drop is counted.

#include <gtest/gtest.h>
#include <time.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <thread>

#include "frame_link.hpp"
#include "loopback_env.hpp"
#include "snbv/dds/frames.hpp"
#include "test_frame.hpp"

namespace snbv::dds {
namespace {

using namespace snbv::dds::testing;  // FrameLink, loopbackConfig, makeFrame, waitUntil
using Clock = std::chrono::steady_clock;

#if defined(__SANITIZE_THREAD__)
constexpr double kCpuScale = 10.0;  // ThreadSanitizer instruments every memory access (5-15x)
#else
constexpr double kCpuScale = 1.0;
#endif

/// CPU time of the calling thread [s]: what a call costs, without the preemption a
/// loaded CI machine adds to wall-clock figures.
double threadCpuS() {
  timespec ts{};
  ::clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

TEST(DdsFlood, ReaderLoopKeepsItsPeriodAndDropsAreCounted) {
  DdsConfig c = loopbackConfig();
  c.qos.depth_image.history_depth = c.qos.camera_info.history_depth = c.qos.masks.history_depth = 2;
  c.max_samples_per_take = 2;
  c.max_pending_frames = 3;
  FrameLink net(c, true);
  ASSERT_TRUE(net.ready);
  const std::uint64_t& delivered = net.delivered;

  std::atomic<bool> stop{false};
  std::atomic<std::uint64_t> written{0};
  double writer_max_s = 0.0;
  double writer_cpu_max_s = 0.0;
  std::thread writer([&] {
    auto f = makeFrame(160, 120, 160, 120, TimePoint{}, 0.0);
    std::uint64_t i = 0;
    while (!stop.load()) {
      ++i;
      f.depth.stamp = f.masks.stamp = TimePoint{std::chrono::milliseconds(i)};
      const auto t0 = Clock::now();
      const double c0 = threadCpuS();
      const Status s = net.pub->publish(f.depth, f.masks);
      writer_cpu_max_s = std::max(writer_cpu_max_s, threadCpuS() - c0);
      writer_max_s = std::max(writer_max_s, std::chrono::duration<double>(Clock::now() - t0).count());
      if (s.isOk()) written.store(i);
    }
  });

  const auto period = std::chrono::milliseconds(20);
  double poll_max_s = 0.0;
  double poll_cpu_max_s = 0.0;
  int cycles = 0;
  auto next = Clock::now();
  // At least 1.5 s and at least 300 frames written (a loaded machine, or TSan, slows the
  // writer; the flood is in frames, not in seconds), at most 60 s.
  const auto end = next + std::chrono::milliseconds(1500);
  const auto give_up = next + std::chrono::seconds(60);
  while ((Clock::now() < end || written.load() < 300u) && Clock::now() < give_up) {
    const auto t0 = Clock::now();
    const double c0 = threadCpuS();
    (void)net.sub->poll();
    poll_cpu_max_s = std::max(poll_cpu_max_s, threadCpuS() - c0);
    poll_max_s = std::max(poll_max_s, std::chrono::duration<double>(Clock::now() - t0).count());
    ++cycles;
    next += period;
    std::this_thread::sleep_until(next);
  }
  stop.store(true);
  writer.join();
  // Drain what is left in the (bounded) reader queues.
  const FrameSubscriberStats& st = net.sub->stats();
  (void)waitUntil(
      [&] { return st.first_seq > 0 && st.mask_samples + st.seq_gaps + st.first_seq - 1u >= written.load(); },
      [&] { (void)net.sub->poll(); }, 2.0);

  const std::uint64_t n = written.load();
  std::printf(
      "flood: %llu frames written (writer max %.2f ms per frame, %.2f ms CPU), %d reader cycles of 20 ms,\n"
      "       poll max %.2f ms (%.2f ms CPU),\n"
      "       %llu masks taken, %llu dropped by KEEP_LAST (seq gaps), %llu frames delivered, max %u "
      "samples/take\n",
      static_cast<unsigned long long>(n), writer_max_s * 1e3, writer_cpu_max_s * 1e3, cycles,
      poll_max_s * 1e3, poll_cpu_max_s * 1e3, static_cast<unsigned long long>(st.mask_samples),
      static_cast<unsigned long long>(st.seq_gaps), static_cast<unsigned long long>(delivered),
      st.max_taken_per_poll);
  EXPECT_GE(n, 300u) << "the writer did not flood";
  EXPECT_GT(n, 2u * static_cast<std::uint64_t>(cycles))
      << "more frames than the reader can take (2 per poll)";
  EXPECT_LE(st.max_taken_per_poll, 2u);  // the structural bound of a poll
  // Bounded cost per call, whatever the flood (CPU time: wall-clock maxima on a loaded
  // machine include preemption, see the printed figures). A poll touching every queued
  // sample of the flood would cost seconds.
  EXPECT_LT(poll_cpu_max_s, 0.05 * kCpuScale);
  EXPECT_LT(writer_cpu_max_s, 0.05 * kCpuScale);  // the writer never stalls on the reader either
  EXPECT_GE(cycles, 20);                          // the loop kept running at its period
  EXPECT_GT(st.seq_gaps, 0u);                     // the flood overflowed the queues...
  EXPECT_EQ(st.mask_samples + st.seq_gaps,
            n - (st.first_seq - 1u));  // ...and every masks message is accounted for
  EXPECT_GT(delivered, 0u);
  EXPECT_LE(delivered, st.mask_samples);
}

}  // namespace
}  // namespace snbv::dds
