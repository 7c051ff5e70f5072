#include "snbv/service/frame_queue.hpp"

#include <poll.h>
#include <sys/eventfd.h>
#include <unistd.h>

#include <algorithm>
#include <cstring>

namespace snbv {

FrameQueue::FrameQueue(int depth, std::size_t depth_px, std::size_t rgb_px)
    : slots_(static_cast<std::size_t>(std::max(depth, 1)) + 1),
      free_(slots_.size()),
      ready_(slots_.size()),
      event_fd_(::eventfd(0, EFD_NONBLOCK | EFD_CLOEXEC)) {
  for (std::uint32_t i = 0; i < slots_.size(); ++i) {
    slots_[i].depth_m.assign(depth_px, 0.0f);
    slots_[i].mask_index.assign(rgb_px, kNoMask);
    (void)free_.tryPush(i);
  }
}

FrameQueue::~FrameQueue() {
  if (event_fd_ >= 0) ::close(event_fd_);
}

bool FrameQueue::push(const DepthImage& depth, const InstanceMasks& masks) noexcept {
  const PinholeIntrinsics& dk = depth.intrinsics;
  const PinholeIntrinsics& rk = masks.intrinsics;
  const std::size_t depth_px = static_cast<std::size_t>(std::max(dk.width_px, 0)) *
                               static_cast<std::size_t>(std::max(dk.height_px, 0));
  const std::size_t rgb_px = static_cast<std::size_t>(std::max(rk.width_px, 0)) *
                             static_cast<std::size_t>(std::max(rk.height_px, 0));
  const std::size_t depth_cap = slots_.front().depth_m.size();
  const std::size_t rgb_cap = slots_.front().mask_index.size();
  if (depth.depth_m == nullptr || depth_px == 0 || depth_px > depth_cap || rgb_px > rgb_cap ||
      (rgb_px > 0 && masks.mask_index == nullptr) || masks.mask_count < 0 ||
      masks.mask_count > InstanceMasks::kMaxMasks) {
    rejected_.fetch_add(1, std::memory_order_relaxed);
    return false;
  }
  std::uint32_t index = 0;
  if (!free_.tryPop(index)) {
    dropped_full_.fetch_add(1, std::memory_order_relaxed);
    return false;
  }
  Slot& s = slots_[index];
  std::memcpy(s.depth_m.data(), depth.depth_m, depth_px * sizeof(float));
  if (rgb_px > 0) std::memcpy(s.mask_index.data(), masks.mask_index, rgb_px);
  s.depth = depth;
  s.depth.depth_m = s.depth_m.data();
  s.masks = masks;
  s.masks.mask_index = rgb_px > 0 ? s.mask_index.data() : nullptr;
  (void)ready_.tryPush(index);  // cannot fail: there are as many places as slots
  pushed_.fetch_add(1, std::memory_order_relaxed);
  const std::size_t q = queued_.fetch_add(1, std::memory_order_relaxed) + 1;
  if (q > high_water_.load(std::memory_order_relaxed)) high_water_.store(q, std::memory_order_relaxed);
  const std::uint64_t one = 1;
  (void)!::write(event_fd_, &one, sizeof one);
  return true;
}

FrameQueue::Slot* FrameQueue::pop() noexcept {
  std::uint32_t index = 0;
  if (!ready_.tryPop(index)) return nullptr;
  queued_.fetch_sub(1, std::memory_order_relaxed);
  return &slots_[index];
}

void FrameQueue::release(Slot* slot) noexcept {
  if (slot == nullptr) return;
  const auto index = static_cast<std::uint32_t>(slot - slots_.data());
  (void)free_.tryPush(index);
}

bool FrameQueue::wait(Duration timeout) noexcept {
  pollfd p{event_fd_, POLLIN, 0};
  const auto ms = std::chrono::duration_cast<std::chrono::milliseconds>(timeout).count();
  const int r = ::poll(&p, 1, static_cast<int>(std::clamp<long long>(ms, 0, 60000)));
  if (r <= 0) return false;
  std::uint64_t value = 0;
  (void)!::read(event_fd_, &value, sizeof value);
  return true;
}

void FrameQueue::wake() noexcept {
  const std::uint64_t one = 1;
  (void)!::write(event_fd_, &one, sizeof one);
}

FrameQueueStats FrameQueue::stats() const noexcept {
  FrameQueueStats s;
  s.pushed = pushed_.load(std::memory_order_relaxed);
  s.dropped_full = dropped_full_.load(std::memory_order_relaxed);
  s.rejected_invalid = rejected_.load(std::memory_order_relaxed);
  s.high_water = high_water_.load(std::memory_order_relaxed);
  s.capacity = slots_.size();
  return s;
}

}  // namespace snbv
