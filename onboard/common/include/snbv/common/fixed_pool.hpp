#pragma once
/// FixedPool<T>: a pool of T whose storage is allocated once, at construction, with a
/// capacity taken from config. O(1) create/destroy through an index free list; objects
/// never move, so pointers and indices stay valid until destroyed. Exhaustion is counted,
/// not thrown: create() returns nullptr. One owner thread (no internal locking).

#include <cassert>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <new>
#include <type_traits>
#include <utility>

namespace snbv {

struct PoolStats {
  std::size_t capacity = 0;
  std::size_t in_use = 0;
  std::size_t high_water = 0;   ///< most objects alive at once
  std::uint64_t exhausted = 0;  ///< create() calls refused because the pool was full
};

template <typename T>
class FixedPool {
 public:
  static constexpr std::uint32_t kNoIndex = 0xFFFFFFFFu;

  /// Allocates storage for `capacity` objects (the only allocation this pool makes).
  explicit FixedPool(std::size_t capacity)
      : capacity_(capacity),
        slots_(std::make_unique<Slot[]>(capacity)),
        next_free_(std::make_unique<std::uint32_t[]>(capacity)),
        alive_(std::make_unique<bool[]>(capacity)) {
    assert(capacity < kNoIndex);
    for (std::size_t i = 0; i < capacity; ++i) {
      next_free_[i] = (i + 1 < capacity) ? static_cast<std::uint32_t>(i + 1) : kNoIndex;
      alive_[i] = false;
    }
    free_head_ = capacity > 0 ? 0u : kNoIndex;
    stats_.capacity = capacity;
  }

  FixedPool(const FixedPool&) = delete;
  FixedPool& operator=(const FixedPool&) = delete;

  ~FixedPool() { clear(); }

  /// Constructs a T in a free slot. Returns nullptr (and counts it) when full.
  template <typename... Args>
  [[nodiscard]] T* create(Args&&... args) noexcept(std::is_nothrow_constructible_v<T, Args...>) {
    if (free_head_ == kNoIndex) {
      ++stats_.exhausted;
      return nullptr;
    }
    const std::uint32_t index = free_head_;
    free_head_ = next_free_[index];
    T* object = ::new (static_cast<void*>(slots_[index].bytes)) T(std::forward<Args>(args)...);
    alive_[index] = true;
    ++stats_.in_use;
    if (stats_.in_use > stats_.high_water) stats_.high_water = stats_.in_use;
    return object;
  }

  /// Destroys an object made by this pool. Precondition: `object` is alive in this pool.
  void destroy(T* object) noexcept {
    const std::uint32_t index = indexOf(object);
    assert(index != kNoIndex && alive_[index]);
    object->~T();
    alive_[index] = false;
    next_free_[index] = free_head_;
    free_head_ = index;
    --stats_.in_use;
  }

  /// Destroys every live object.
  void clear() noexcept {
    for (std::size_t i = 0; i < capacity_; ++i) {
      if (alive_[i]) destroy(at(static_cast<std::uint32_t>(i)));
    }
  }

  /// Slot index of a pointer made by this pool, kNoIndex for any other pointer.
  [[nodiscard]] std::uint32_t indexOf(const T* object) const noexcept {
    const auto* base = reinterpret_cast<const unsigned char*>(slots_.get());
    const auto* p = reinterpret_cast<const unsigned char*>(object);
    if (p < base || p >= base + capacity_ * sizeof(Slot)) return kNoIndex;
    const auto offset = static_cast<std::size_t>(p - base);
    if (offset % sizeof(Slot) != 0) return kNoIndex;
    return static_cast<std::uint32_t>(offset / sizeof(Slot));
  }

  /// The object in slot `index`. Precondition: isAlive(index).
  [[nodiscard]] T* at(std::uint32_t index) noexcept {
    return std::launder(reinterpret_cast<T*>(slots_[index].bytes));
  }
  [[nodiscard]] const T* at(std::uint32_t index) const noexcept {
    return std::launder(reinterpret_cast<const T*>(slots_[index].bytes));
  }
  [[nodiscard]] bool isAlive(std::uint32_t index) const noexcept {
    return index < capacity_ && alive_[index];
  }

  [[nodiscard]] std::size_t capacity() const noexcept { return capacity_; }
  [[nodiscard]] std::size_t size() const noexcept { return stats_.in_use; }
  [[nodiscard]] bool full() const noexcept { return free_head_ == kNoIndex; }
  [[nodiscard]] const PoolStats& stats() const noexcept { return stats_; }

 private:
  struct Slot {
    alignas(T) unsigned char bytes[sizeof(T)];
  };

  std::size_t capacity_;
  std::unique_ptr<Slot[]> slots_;
  std::unique_ptr<std::uint32_t[]> next_free_;
  std::unique_ptr<bool[]> alive_;
  std::uint32_t free_head_ = kNoIndex;
  PoolStats stats_;
};

}  // namespace snbv
