#pragma once
/// Block index → pool slot, a fixed-capacity open-addressing hash table (linear probing,
/// backward-shift deletion, no tombstones). Allocates once, at construction; never after.
/// One owner thread.

#include <cstddef>
#include <cstdint>
#include <memory>

namespace snbv::mapping {

/// Integer coordinates of a block (block edge = n · voxel size) or of a voxel.
struct GridIndex {
  std::int32_t x = 0;
  std::int32_t y = 0;
  std::int32_t z = 0;
  friend constexpr bool operator==(const GridIndex&, const GridIndex&) = default;
};

inline constexpr std::uint32_t kNoSlot = 0xFFFFFFFFu;

class BlockHash {
 public:
  /// Room for `max_entries` keys; the table has the next power of two ≥ 2·max_entries
  /// buckets (load ≤ 0.5). Memory: 12 bytes per bucket.
  explicit BlockHash(std::size_t max_entries);

  /// Slot stored for `key`, kNoSlot if absent. O(1) expected.
  [[nodiscard]] std::uint32_t find(const GridIndex& key) const noexcept;
  /// Inserts or overwrites. False (nothing changed) when max_entries keys are stored
  /// already or a coordinate is outside ±2^20 blocks.
  [[nodiscard]] bool insert(const GridIndex& key, std::uint32_t slot) noexcept;
  /// Removes `key`; false if it was absent.
  bool erase(const GridIndex& key) noexcept;
  void clear() noexcept;

  [[nodiscard]] std::size_t size() const noexcept { return size_; }
  [[nodiscard]] std::size_t maxEntries() const noexcept { return max_entries_; }
  [[nodiscard]] std::size_t bucketCount() const noexcept { return mask_ + 1; }

  /// True when every coordinate fits the packed key (±2^20 blocks).
  [[nodiscard]] static bool representable(const GridIndex& key) noexcept;

 private:
  static constexpr std::uint64_t kEmpty = ~std::uint64_t{0};
  [[nodiscard]] static std::uint64_t pack(const GridIndex& k) noexcept;
  [[nodiscard]] static std::size_t hash(std::uint64_t packed) noexcept;

  std::size_t max_entries_;
  std::size_t mask_;
  std::size_t size_ = 0;
  std::unique_ptr<std::uint64_t[]> keys_;
  std::unique_ptr<std::uint32_t[]> slots_;
};

}  // namespace snbv::mapping
