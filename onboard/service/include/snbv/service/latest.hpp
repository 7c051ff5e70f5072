#pragma once
/// Latest<T>: hands the most recent value from one writer thread to one reader thread
/// without either ever waiting (a triple buffer). The writer fills its back slot and
/// publishes it; the reader takes the newest published slot and may read it for as long as
/// it likes — the writer never touches that slot until the reader takes a newer one.
/// A value the reader did not take before the next publish is superseded (that is the
/// point: the control loop wants the latest trajectory, not a queue of them).
///
/// Storage: three T, inline; no allocation. T is copied only by the caller (write() hands
/// out a reference to fill). Wait-free: one atomic exchange per publish and per take.

#include <array>
#include <atomic>
#include <cstdint>

namespace snbv {

template <typename T>
class Latest {
 public:
  Latest() = default;
  Latest(const Latest&) = delete;
  Latest& operator=(const Latest&) = delete;

  /// Writer thread: the slot to fill before publish(). Stays the writer's until publish().
  [[nodiscard]] T& back() noexcept { return slots_[back_]; }
  /// Writer thread: makes back() the newest value; the writer gets a fresh back slot.
  void publish() noexcept {
    const std::uint8_t old =
        middle_.exchange(static_cast<std::uint8_t>(back_ | kFresh), std::memory_order_acq_rel);
    back_ = old & kIndex;
    ++published_;
  }
  /// Writer thread: copies `value` into the back slot and publishes it.
  void publish(const T& value) noexcept {
    back() = value;
    publish();
  }

  /// Reader thread: takes the newest published value if there is one the reader has not
  /// taken yet. Returns true when front() changed.
  bool take() noexcept {
    if ((middle_.load(std::memory_order_relaxed) & kFresh) == 0) return false;
    const std::uint8_t old = middle_.exchange(front_, std::memory_order_acq_rel);
    front_ = old & kIndex;
    has_front_ = true;
    return true;
  }
  /// Reader thread: the value last taken (valid once take() returned true).
  [[nodiscard]] const T& front() const noexcept { return slots_[front_]; }
  [[nodiscard]] bool hasValue() const noexcept { return has_front_; }
  /// Writer thread: values published so far.
  [[nodiscard]] std::uint64_t published() const noexcept { return published_; }

 private:
  static constexpr std::uint8_t kIndex = 0x3;
  static constexpr std::uint8_t kFresh = 0x4;
  std::array<T, 3> slots_{};
  std::uint8_t back_ = 0;                // writer's
  std::atomic<std::uint8_t> middle_{1};  // shared: index | fresh bit
  std::uint8_t front_ = 2;               // reader's
  bool has_front_ = false;
  std::uint64_t published_ = 0;
};

}  // namespace snbv
