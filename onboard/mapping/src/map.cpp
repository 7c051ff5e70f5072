#include "snbv/mapping/map.hpp"

#include <algorithm>
#include <limits>

namespace snbv::mapping {

const char* toString(VoxelState s) noexcept {
  switch (s) {
    case VoxelState::kUnknown: return "unknown";
    case VoxelState::kFree: return "free";
    case VoxelState::kOccupied: return "occupied";
  }
  return "?";
}

Result<std::unique_ptr<SemanticTsdfMap>> SemanticTsdfMap::create(const MappingConfig& c) {
  if (!(c.voxel_size_m > 0.0 && c.voxel_size_m <= 10.0))
    return Err(Status(StatusCode::kInvalidArgument, "mapping: voxel_size_m must be in (0, 10]"));
  if (c.block_voxels != 8 && c.block_voxels != 16)
    return Err(Status(StatusCode::kInvalidArgument, "mapping: block_voxels must be 8 or 16"));
  if (c.pool_blocks < 1 || c.pool_blocks > (std::int64_t{1} << 24))
    return Err(Status(StatusCode::kInvalidArgument, "mapping: pool_blocks must be in [1, 2^24]"));
  if (!(c.truncation_voxels >= 1.0) || !(c.occupied_band_voxels > 0.0) ||
      c.occupied_band_voxels > c.truncation_voxels)
    return Err(
        Status(StatusCode::kInvalidArgument,
               "mapping: need truncation_voxels >= 1 and 0 < occupied_band_voxels <= truncation_voxels"));
  if (!(c.min_weight >= 0.0) || !(c.max_weight > c.min_weight))
    return Err(Status(StatusCode::kInvalidArgument, "mapping: need 0 <= min_weight < max_weight"));
  if (!(c.min_range_m >= 0.0) || !(c.max_range_m > c.min_range_m))
    return Err(Status(StatusCode::kInvalidArgument, "mapping: need 0 <= min_range_m < max_range_m"));
  if (!(c.evict_distance_m >= c.max_range_m))
    return Err(Status(StatusCode::kInvalidArgument,
                      "mapping: evict_distance_m must be >= max_range_m (never evict inside the frustum)"));
  if (c.evict_batch_blocks < 1)
    return Err(Status(StatusCode::kInvalidArgument, "mapping: evict_batch_blocks must be >= 1"));
  if (c.max_image_width_px < 1 || c.max_image_height_px < 1)
    return Err(Status(StatusCode::kInvalidArgument, "mapping: max image size must be positive"));
  return std::unique_ptr<SemanticTsdfMap>(new SemanticTsdfMap(c));
}

double SemanticTsdfMap::memoryBytes(const MappingConfig& c) noexcept {
  const double blocks = static_cast<double>(std::max<std::int64_t>(c.pool_blocks, 0));
  const double n = c.block_voxels;
  const double per_block = n * n * n * static_cast<double>(sizeof(TsdfVoxel) + sizeof(LabelVoxel)) +
                           static_cast<double>(sizeof(BlockHeader) + sizeof(std::uint32_t) + sizeof(bool)) +
                           static_cast<double>(sizeof(EvictCandidate));
  // BlockHash: a power of two of at least 2 buckets per entry, a u64 key and a u32 slot each.
  double buckets = 16.0;
  while (buckets < 2.0 * blocks) buckets *= 2.0;
  return blocks * per_block + buckets * static_cast<double>(sizeof(std::uint64_t) + sizeof(std::uint32_t));
}

SemanticTsdfMap::SemanticTsdfMap(const MappingConfig& c)
    : config_(c),
      n_(c.block_voxels),
      shift_(c.block_voxels == 16 ? 4 : 3),
      voxels_per_block_(c.block_voxels * c.block_voxels * c.block_voxels),
      voxel_size_m_(static_cast<float>(c.voxel_size_m)),
      inv_voxel_size_(static_cast<float>(1.0 / c.voxel_size_m)),
      block_size_m_(static_cast<float>(c.voxel_size_m * c.block_voxels)),
      truncation_m_(static_cast<float>(c.truncation_voxels * c.voxel_size_m)),
      thresholds_{static_cast<float>(c.min_weight),
                  static_cast<float>(c.occupied_band_voxels * c.voxel_size_m), c.occupied_behind_surface},
      pool_(static_cast<std::size_t>(c.pool_blocks)),
      hash_(static_cast<std::size_t>(c.pool_blocks)),
      // Value-initialised: every page is touched now, so memory use is fixed from start-up.
      tsdf_(std::make_unique<TsdfVoxel[]>(static_cast<std::size_t>(c.pool_blocks) *
                                          static_cast<std::size_t>(voxels_per_block_))),
      labels_(std::make_unique<LabelVoxel[]>(static_cast<std::size_t>(c.pool_blocks) *
                                             static_cast<std::size_t>(voxels_per_block_))),
      evict_scratch_(std::make_unique<EvictCandidate[]>(static_cast<std::size_t>(c.pool_blocks))) {}

SemanticTsdfMap::~SemanticTsdfMap() = default;

std::uint32_t SemanticTsdfMap::allocateBlock(const GridIndex& block, const Eigen::Vector3f& vehicle_W,
                                             bool* created) noexcept {
  if (created != nullptr) *created = false;
  const std::uint32_t found = hash_.find(block);
  if (found != kNoSlot) return found;
  if (!BlockHash::representable(block)) {
    ++counters_.out_of_grid;
    return kNoSlot;
  }
  if (pool_.full() && !(evictFor(vehicle_W))) {
    ++counters_.blocks_refused;
    return kNoSlot;
  }
  BlockHeader* h = pool_.create();
  if (h == nullptr) {
    ++counters_.blocks_refused;
    return kNoSlot;
  }
  h->index = block;
  h->classes = {};
  h->last_update_frame = 0;  // never updated yet
  const std::uint32_t slot = pool_.indexOf(h);
  if (!hash_.insert(block, slot)) {  // cannot happen: hash sized for the pool
    pool_.destroy(h);
    ++counters_.blocks_refused;
    return kNoSlot;
  }
  std::fill_n(tsdfBlock(slot), voxels_per_block_, TsdfVoxel{});
  std::fill_n(labelBlock(slot), voxels_per_block_, LabelVoxel{});
  ++counters_.blocks_allocated;
  if (created != nullptr) *created = true;
  return slot;
}

void SemanticTsdfMap::releaseBlock(std::uint32_t slot) noexcept {
  BlockHeader* h = pool_.at(slot);
  (void)hash_.erase(h->index);
  pool_.destroy(h);
}

void SemanticTsdfMap::clear() noexcept {
  pool_.clear();
  hash_.clear();
}

Status SemanticTsdfMap::setProtectedRegions(std::span<const Aabb> regions) noexcept {
  if (regions.size() > kMaxProtectedRegions)
    return {StatusCode::kInvalidArgument, "mapping: more protected regions than kMaxProtectedRegions"};
  for (const Aabb& r : regions) {
    if (!r.min_W.allFinite() || !r.max_W.allFinite())
      return {StatusCode::kInvalidArgument, "mapping: protected region is not finite"};
  }
  std::copy(regions.begin(), regions.end(), protected_.begin());
  protected_count_ = regions.size();
  return Status::ok();
}

bool SemanticTsdfMap::isProtected(const GridIndex& b) const noexcept {
  const Eigen::Vector3f lo(static_cast<float>(b.x) * block_size_m_, static_cast<float>(b.y) * block_size_m_,
                           static_cast<float>(b.z) * block_size_m_);
  const Eigen::Vector3f hi = lo + Eigen::Vector3f::Constant(block_size_m_);
  for (std::size_t i = 0; i < protected_count_; ++i) {
    const Aabb& r = protected_[i];
    if ((lo.array() <= r.max_W.array()).all() && (hi.array() >= r.min_W.array()).all()) return true;
  }
  return false;
}

bool SemanticTsdfMap::evictFor(const Eigen::Vector3f& vehicle_W) noexcept {
  if (eviction_exhausted_this_frame_) return false;
  ++counters_.eviction_passes;
  const float min_d = static_cast<float>(config_.evict_distance_m);
  const float min_d_sq = min_d * min_d;
  const float half = 0.5f * block_size_m_;
  std::size_t count = 0;
  for (std::uint32_t s = 0; s < slotCapacity(); ++s) {
    if (!pool_.isAlive(s)) continue;
    const BlockHeader& h = header(s);
    const Eigen::Vector3f c(static_cast<float>(h.index.x) * block_size_m_ + half,
                            static_cast<float>(h.index.y) * block_size_m_ + half,
                            static_cast<float>(h.index.z) * block_size_m_ + half);
    const float d_sq = (c - vehicle_W).squaredNorm();
    // Never a block this frame has already written (its update would be lost).
    const bool written_now = h.last_update_frame != 0 && h.last_update_frame == frame_counter_;
    if (d_sq <= min_d_sq || written_now || isProtected(h.index)) continue;
    evict_scratch_[count++] = {d_sq, s};
  }
  if (count == 0) {
    eviction_exhausted_this_frame_ = true;
    return false;
  }
  const std::size_t batch = std::min(count, static_cast<std::size_t>(config_.evict_batch_blocks));
  EvictCandidate* first = evict_scratch_.get();
  if (batch < count) {
    std::nth_element(
        first, first + (batch - 1), first + count,
        [](const EvictCandidate& a, const EvictCandidate& b) { return a.distance_sq > b.distance_sq; });
  }
  for (std::size_t i = 0; i < batch; ++i) releaseBlock(first[i].slot);
  counters_.blocks_evicted += batch;
  return true;
}

MapStats SemanticTsdfMap::stats() const noexcept {
  MapStats s = counters_;
  s.blocks_in_use = pool_.size();
  s.blocks_capacity = pool_.capacity();
  s.blocks_high_water = pool_.stats().high_water;
  return s;
}

VoxelView SemanticTsdfMap::voxel(const GridIndex& v) const noexcept {
  VoxelView view;
  const std::uint32_t slot = hash_.find(blockOfVoxel(v));
  if (slot == kNoSlot) return view;
  const int i = linearInBlock(v);
  view.tsdf = tsdfBlock(slot) + i;
  view.label = labelBlock(slot) + i;
  view.state = stateOf(*view.tsdf);
  return view;
}

float SemanticTsdfMap::distanceAt(const Eigen::Vector3f& p_W) const noexcept {
  const VoxelView v = voxelAt(p_W);
  if (v.state == VoxelState::kUnknown) return std::numeric_limits<float>::quiet_NaN();
  return v.tsdf->distance_m;
}

LabelVoxel SemanticTsdfMap::labelAt(const Eigen::Vector3f& p_W) const noexcept {
  const VoxelView v = voxelAt(p_W);
  return v.label != nullptr ? *v.label : LabelVoxel{};
}

StateCounts SemanticTsdfMap::countStates() const noexcept {
  StateCounts c;
  forEachBlock([&](std::uint32_t s) {
    const TsdfVoxel* t = tsdfBlock(s);
    for (int i = 0; i < voxels_per_block_; ++i) {
      switch (stateOf(t[i])) {
        case VoxelState::kUnknown: ++c.unknown; break;
        case VoxelState::kFree: ++c.free; break;
        case VoxelState::kOccupied: ++c.occupied; break;
      }
    }
  });
  return c;
}

StateCounts SemanticTsdfMap::countStates(const Aabb& region) const noexcept {
  StateCounts c;
  if (!region.min_W.allFinite() || !region.max_W.allFinite()) return c;
  // Voxels whose centre is inside the region.
  const GridIndex lo = voxelIndexOf(region.min_W - Eigen::Vector3f::Constant(0.5f * voxel_size_m_));
  const GridIndex hi = voxelIndexOf(region.max_W - Eigen::Vector3f::Constant(0.5f * voxel_size_m_));
  for (int z = lo.z + 1; z <= hi.z; ++z) {
    for (int y = lo.y + 1; y <= hi.y; ++y) {
      for (int x = lo.x + 1; x <= hi.x; ++x) {
        switch (voxel({x, y, z}).state) {
          case VoxelState::kUnknown: ++c.unknown; break;
          case VoxelState::kFree: ++c.free; break;
          case VoxelState::kOccupied: ++c.occupied; break;
        }
      }
    }
  }
  return c;
}

}  // namespace snbv::mapping
