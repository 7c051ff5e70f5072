#pragma once
/// Counts heap allocations (malloc, calloc, realloc, aligned_alloc, posix_memalign,
/// memalign, valloc and every operator new, which goes through malloc) made inside a
/// scope, so that a test can prove "zero allocations per cycle":
///
///   AllocationCounter heap;            // counts this thread's allocations from here on
///   integrate(frame);
///   EXPECT_EQ(heap.count(), 0u);
///
/// Linked into test binaries only (target snbv::testing): it interposes the C allocator.
/// In a plain build it wraps glibc's __libc_* functions; under AddressSanitizer or
/// ThreadSanitizer it uses the sanitizer's malloc hooks instead.

#include <cstdint>

namespace snbv::testing {

enum class CountScope {
  kThisThread,  ///< allocations made by the thread that created the counter
  kAllThreads,  ///< allocations made by any thread
};

class AllocationCounter {
 public:
  explicit AllocationCounter(CountScope scope = CountScope::kThisThread) noexcept;
  AllocationCounter(const AllocationCounter&) = delete;
  AllocationCounter& operator=(const AllocationCounter&) = delete;

  /// Allocations since construction or the last reset().
  [[nodiscard]] std::uint64_t count() const noexcept;
  /// Bytes requested by those allocations.
  [[nodiscard]] std::uint64_t bytes() const noexcept;
  void reset() noexcept;

 private:
  CountScope scope_;
  std::uint64_t start_count_;
  std::uint64_t start_bytes_;
};

/// Total allocations made by the calling thread / by all threads since process start.
[[nodiscard]] std::uint64_t threadAllocations() noexcept;
[[nodiscard]] std::uint64_t processAllocations() noexcept;
/// True when allocations are being counted at all (false only if the interposition
/// failed to take effect, which the utility's own tests check).
[[nodiscard]] bool countingActive() noexcept;

}  // namespace snbv::testing
