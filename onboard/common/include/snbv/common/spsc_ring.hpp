#pragma once
/// SpscRing<T>: a bounded single-producer/single-consumer queue between two threads.
///
/// Capacity is fixed at construction (rounded up to a power of two); the only allocation
/// is that one. tryPush/tryPop are wait-free and allocation-free. A push into a full ring
/// fails and is counted (`rejected()`), never blocks and never overwrites; the owner of
/// the ring decides what to do with the item (drop and count, keep the previous one, …).
/// Exactly one thread may push and exactly one thread may pop.

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <new>
#include <optional>
#include <type_traits>
#include <utility>

namespace snbv {

inline constexpr std::size_t kCacheLine = 64;

template <typename T>
class SpscRing {
  static_assert(std::is_nothrow_move_constructible_v<T> && std::is_nothrow_move_assignable_v<T>,
                "ring items must move without throwing");

 public:
  explicit SpscRing(std::size_t min_capacity)
      : capacity_(roundUpPow2(min_capacity)),
        mask_(capacity_ - 1),
        items_(std::make_unique<T[]>(capacity_)) {}

  SpscRing(const SpscRing&) = delete;
  SpscRing& operator=(const SpscRing&) = delete;

  /// Producer thread. False (and counted) when the ring is full.
  [[nodiscard]] bool tryPush(T item) noexcept {
    const std::size_t head = head_.load(std::memory_order_relaxed);
    if (head - tail_cache_ >= capacity_) {
      tail_cache_ = tail_.load(std::memory_order_acquire);
      if (head - tail_cache_ >= capacity_) {
        rejected_.fetch_add(1, std::memory_order_relaxed);
        return false;
      }
    }
    items_[head & mask_] = std::move(item);
    head_.store(head + 1, std::memory_order_release);
    const std::size_t depth = head + 1 - tail_cache_;
    if (depth > high_water_.load(std::memory_order_relaxed)) {
      high_water_.store(depth, std::memory_order_relaxed);
    }
    return true;
  }

  /// Consumer thread. Moves the oldest item into `out`; false when empty.
  [[nodiscard]] bool tryPop(T& out) noexcept {
    const std::size_t tail = tail_.load(std::memory_order_relaxed);
    if (tail == head_cache_) {
      head_cache_ = head_.load(std::memory_order_acquire);
      if (tail == head_cache_) return false;
    }
    out = std::move(items_[tail & mask_]);
    tail_.store(tail + 1, std::memory_order_release);
    return true;
  }

  /// Approximate number of queued items (exact when both sides are quiet).
  [[nodiscard]] std::size_t size() const noexcept {
    return head_.load(std::memory_order_acquire) - tail_.load(std::memory_order_acquire);
  }
  [[nodiscard]] std::size_t capacity() const noexcept { return capacity_; }
  /// Pushes refused because the ring was full, since construction.
  [[nodiscard]] std::uint64_t rejected() const noexcept { return rejected_.load(std::memory_order_relaxed); }
  /// Deepest the ring has been, as seen by the producer (may lag by the consumer's pops).
  [[nodiscard]] std::size_t highWater() const noexcept { return high_water_.load(std::memory_order_relaxed); }

 private:
  static std::size_t roundUpPow2(std::size_t n) noexcept {
    std::size_t c = 1;
    while (c < n) c <<= 1;
    return c;
  }

  const std::size_t capacity_;
  const std::size_t mask_;
  std::unique_ptr<T[]> items_;

  alignas(kCacheLine) std::atomic<std::size_t> head_{0};  // written by the producer
  std::size_t tail_cache_ = 0;                            // producer's view of tail_
  std::atomic<std::size_t> high_water_{0};
  std::atomic<std::uint64_t> rejected_{0};
  alignas(kCacheLine) std::atomic<std::size_t> tail_{0};  // written by the consumer
  std::size_t head_cache_ = 0;                            // consumer's view of head_
};

}  // namespace snbv
