#pragma once
/// FrameQueue: camera frames from one producer (the DDS subscriber, or the in-process SIL)
/// to the mapping thread, in fixed slots allocated at start-up.
///
/// push() copies the depth image and the instance-mask image into a free slot and queues
/// it; the mapping thread pops slots in arrival order and gives each back with release().
/// Slots: `depth` queued + 1 being integrated. Nothing is dropped silently:
///   - rule 1 (arrival): no free slot (the mapping thread is `depth` frames behind)
///     → the arriving frame is dropped, counted in `dropped_full`;
///   - rule 2 (age): the mapping thread drops a frame older than max_frame_age_s when its
///     turn comes (the service counts it as `dropped_stale`);
///   - a frame larger than the slots, or without data, is rejected (`rejected_invalid`).
/// The consumer can block on wait() (an eventfd the producer signals). Wait-free push/pop,
/// no allocation after construction.

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include "snbv/common/clock.hpp"
#include "snbv/common/spsc_ring.hpp"
#include "snbv/msgs/frames.hpp"

namespace snbv {

struct FrameQueueStats {
  std::uint64_t pushed = 0;            ///< frames accepted into a slot
  std::uint64_t dropped_full = 0;      ///< rule 1: no free slot at arrival
  std::uint64_t rejected_invalid = 0;  ///< larger than a slot, null data, bad intrinsics
  std::size_t high_water = 0;          ///< most frames queued at once
  std::size_t capacity = 0;            ///< slots (frames that can wait while none is being integrated)
};

class FrameQueue {
 public:
  /// One frame in a slot: views into the slot's own buffers.
  struct Slot {
    DepthImage depth;
    InstanceMasks masks;
    std::vector<float> depth_m;  // sized at construction, never resized
    std::vector<std::uint8_t> mask_index;
  };

  /// `depth`: frames that may wait; slots hold up to depth_px depth pixels and rgb_px
  /// mask pixels. Start-up only (allocates depth + 1 slots and an eventfd).
  FrameQueue(int depth, std::size_t depth_px, std::size_t rgb_px);
  ~FrameQueue();
  FrameQueue(const FrameQueue&) = delete;
  FrameQueue& operator=(const FrameQueue&) = delete;

  /// Producer thread (exactly one). Copies the frame; false when dropped (rule 1) or
  /// rejected. O(pixels) memcpy, no allocation, never blocks.
  bool push(const DepthImage& depth, const InstanceMasks& masks) noexcept;

  /// Consumer thread. The oldest queued slot, or nullptr. Give it back with release().
  [[nodiscard]] Slot* pop() noexcept;
  void release(Slot* slot) noexcept;
  /// Consumer thread: blocks up to `timeout` (real time) for a push; true if woken by one.
  bool wait(Duration timeout) noexcept;
  /// Any thread: wakes a waiting consumer (shutdown).
  void wake() noexcept;

  [[nodiscard]] FrameQueueStats stats() const noexcept;

 private:
  std::vector<Slot> slots_;
  SpscRing<std::uint32_t> free_;   // consumer → producer
  SpscRing<std::uint32_t> ready_;  // producer → consumer
  int event_fd_ = -1;
  std::atomic<std::uint64_t> pushed_{0};
  std::atomic<std::uint64_t> dropped_full_{0};
  std::atomic<std::uint64_t> rejected_{0};
  std::atomic<std::size_t> queued_{0};
  std::atomic<std::size_t> high_water_{0};
};

}  // namespace snbv
