#include "snbv/mapping/block_hash.hpp"

namespace snbv::mapping {

namespace {
constexpr std::int32_t kCoordLimit = 1 << 20;
std::size_t bucketsFor(std::size_t max_entries) {
  std::size_t n = 16;
  while (n < 2 * max_entries) n <<= 1;
  return n;
}
}  // namespace

BlockHash::BlockHash(std::size_t max_entries)
    : max_entries_(max_entries),
      mask_(bucketsFor(max_entries) - 1),
      keys_(std::make_unique<std::uint64_t[]>(mask_ + 1)),
      slots_(std::make_unique<std::uint32_t[]>(mask_ + 1)) {
  clear();
}

bool BlockHash::representable(const GridIndex& k) noexcept {
  return k.x >= -kCoordLimit && k.x < kCoordLimit && k.y >= -kCoordLimit && k.y < kCoordLimit &&
         k.z >= -kCoordLimit && k.z < kCoordLimit;
}

std::uint64_t BlockHash::pack(const GridIndex& k) noexcept {
  const auto field = [](std::int32_t c) {
    return static_cast<std::uint64_t>(static_cast<std::uint32_t>(c + kCoordLimit)) & 0x1FFFFFu;
  };
  return field(k.x) | (field(k.y) << 21) | (field(k.z) << 42);
}

std::size_t BlockHash::hash(std::uint64_t x) noexcept {
  // splitmix64 finaliser: neighbouring blocks land in unrelated buckets.
  x ^= x >> 30;
  x *= 0xbf58476d1ce4e5b9ull;
  x ^= x >> 27;
  x *= 0x94d049bb133111ebull;
  x ^= x >> 31;
  return static_cast<std::size_t>(x);
}

void BlockHash::clear() noexcept {
  for (std::size_t i = 0; i <= mask_; ++i) keys_[i] = kEmpty;
  size_ = 0;
}

std::uint32_t BlockHash::find(const GridIndex& key) const noexcept {
  if (!representable(key)) return kNoSlot;
  const std::uint64_t packed = pack(key);
  for (std::size_t i = hash(packed) & mask_;; i = (i + 1) & mask_) {
    if (keys_[i] == packed) return slots_[i];
    if (keys_[i] == kEmpty) return kNoSlot;
  }
}

bool BlockHash::insert(const GridIndex& key, std::uint32_t slot) noexcept {
  if (!representable(key)) return false;
  const std::uint64_t packed = pack(key);
  for (std::size_t i = hash(packed) & mask_;; i = (i + 1) & mask_) {
    if (keys_[i] == packed) {
      slots_[i] = slot;
      return true;
    }
    if (keys_[i] == kEmpty) {
      if (size_ >= max_entries_) return false;
      keys_[i] = packed;
      slots_[i] = slot;
      ++size_;
      return true;
    }
  }
}

bool BlockHash::erase(const GridIndex& key) noexcept {
  if (!representable(key)) return false;
  const std::uint64_t packed = pack(key);
  std::size_t i = hash(packed) & mask_;
  for (;; i = (i + 1) & mask_) {
    if (keys_[i] == kEmpty) return false;
    if (keys_[i] == packed) break;
  }
  // Backward-shift deletion: pull later members of the probe run into the hole so that
  // lookups never need tombstones.
  std::size_t hole = i;
  for (std::size_t j = (hole + 1) & mask_; keys_[j] != kEmpty; j = (j + 1) & mask_) {
    const std::size_t home = hash(keys_[j]) & mask_;
    // Move j into the hole if its home is not in the cyclic range (hole, j].
    const bool home_in_range = hole <= j ? (home > hole && home <= j) : (home > hole || home <= j);
    if (!home_in_range) {
      keys_[hole] = keys_[j];
      slots_[hole] = slots_[j];
      hole = j;
    }
  }
  keys_[hole] = kEmpty;
  --size_;
  return true;
}

}  // namespace snbv::mapping
