#include "snbv/testing/allocation_counter.hpp"

#include <atomic>
#include <cerrno>
#include <cstddef>
#include <cstdlib>

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define SNBV_SANITIZER_HOOKS 1
// Part of the sanitizer runtimes' public allocator interface (GCC ships the runtime but
// not this header).
extern "C" int __sanitizer_install_malloc_and_free_hooks(void (*malloc_hook)(const volatile void*,
                                                                             std::size_t),
                                                         void (*free_hook)(const volatile void*));
#else
#define SNBV_SANITIZER_HOOKS 0
#endif

namespace {

// initial-exec TLS in the executable: reading it never allocates, so it is safe inside
// the allocator.
__attribute__((tls_model("initial-exec"))) thread_local std::uint64_t t_count = 0;
__attribute__((tls_model("initial-exec"))) thread_local std::uint64_t t_bytes = 0;
std::atomic<std::uint64_t> g_count{0};
std::atomic<std::uint64_t> g_bytes{0};

inline void noteAllocation(std::size_t size) noexcept {
  ++t_count;
  t_bytes += size;
  g_count.fetch_add(1, std::memory_order_relaxed);
  g_bytes.fetch_add(size, std::memory_order_relaxed);
}

std::uint64_t threadBytes() noexcept {
  return *static_cast<volatile std::uint64_t*>(&t_bytes);
}

}  // namespace

#if SNBV_SANITIZER_HOOKS

namespace {
void onMalloc(const volatile void* /*ptr*/, std::size_t size) {
  noteAllocation(size);
}
void onFree(const volatile void* /*ptr*/) {}
const int g_installed = __sanitizer_install_malloc_and_free_hooks(onMalloc, onFree);
}  // namespace

#else  // interpose glibc's allocator

extern "C" {
void* __libc_malloc(std::size_t size);
void* __libc_calloc(std::size_t n, std::size_t size);
void* __libc_realloc(void* ptr, std::size_t size);
void* __libc_memalign(std::size_t alignment, std::size_t size);
void* __libc_valloc(std::size_t size);
void __libc_free(void* ptr);

void* malloc(std::size_t size) {
  noteAllocation(size);
  return __libc_malloc(size);
}
void* calloc(std::size_t n, std::size_t size) {
  noteAllocation(n * size);
  return __libc_calloc(n, size);
}
void* realloc(void* ptr, std::size_t size) {
  if (size != 0) noteAllocation(size);
  return __libc_realloc(ptr, size);
}
void free(void* ptr) {
  __libc_free(ptr);
}
void* memalign(std::size_t alignment, std::size_t size) {
  noteAllocation(size);
  return __libc_memalign(alignment, size);
}
void* aligned_alloc(std::size_t alignment, std::size_t size) {
  noteAllocation(size);
  return __libc_memalign(alignment, size);
}
void* valloc(std::size_t size) {
  noteAllocation(size);
  return __libc_valloc(size);
}
int posix_memalign(void** out, std::size_t alignment, std::size_t size) {
  if (alignment < sizeof(void*) || (alignment & (alignment - 1)) != 0) return EINVAL;
  noteAllocation(size);
  void* p = __libc_memalign(alignment, size);
  if (p == nullptr) return ENOMEM;
  *out = p;
  return 0;
}
}  // extern "C"

#endif

namespace snbv::testing {

AllocationCounter::AllocationCounter(CountScope scope) noexcept
    : scope_(scope),
      start_count_(scope == CountScope::kThisThread ? threadAllocations() : processAllocations()),
      start_bytes_(scope == CountScope::kThisThread ? threadBytes()
                                                    : g_bytes.load(std::memory_order_relaxed)) {}

std::uint64_t AllocationCounter::count() const noexcept {
  return (scope_ == CountScope::kThisThread ? threadAllocations() : processAllocations()) - start_count_;
}

std::uint64_t AllocationCounter::bytes() const noexcept {
  return (scope_ == CountScope::kThisThread ? threadBytes() : g_bytes.load(std::memory_order_relaxed)) -
         start_bytes_;
}

void AllocationCounter::reset() noexcept {
  start_count_ = scope_ == CountScope::kThisThread ? threadAllocations() : processAllocations();
  start_bytes_ = scope_ == CountScope::kThisThread ? threadBytes() : g_bytes.load(std::memory_order_relaxed);
}

// Volatile reads: compilers assume malloc touches no user memory, and would otherwise fold
// a count read before and after an allocation in the same function into one value.
std::uint64_t threadAllocations() noexcept {
  return *static_cast<volatile std::uint64_t*>(&t_count);
}
std::uint64_t processAllocations() noexcept {
  return g_count.load(std::memory_order_relaxed);
}

bool countingActive() noexcept {
  const std::uint64_t before = threadAllocations();
  void* volatile p = std::malloc(16);
  std::free(p);
  return threadAllocations() != before;
}

}  // namespace snbv::testing
