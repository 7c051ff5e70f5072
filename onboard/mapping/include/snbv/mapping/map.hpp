#pragma once
/// SemanticTsdfMap: the occupancy TSDF layer M_o and the labelled layer M_l of the paper
/// (§3.2–3.3) over one voxel-hashed block grid, in fixed memory.
///
/// Storage: blocks of n³ voxels (n = block_voxels) in slots of a FixedPool sized at
/// creation (pool_blocks); voxel arrays of both layers are flat arrays indexed by slot.
/// Block index → slot is a fixed-capacity BlockHash. Nothing allocates after create().
/// Memory ≈ pool_blocks · n³ · 16 B (+ 24 B per hash bucket, + scratch per block).
///
/// Pool-full policy: when a block is needed and the pool is full, one eviction pass frees
/// up to evict_batch_blocks of the blocks farthest from the vehicle, among those whose
/// centre is farther than evict_distance_m, that the current frame has not written, and
/// that lie outside every protected region (setProtectedRegions, e.g. targets'
/// surroundings). Evicted blocks become UNKNOWN.
/// If nothing is evictable, the block is refused (counted) and the caller skips it.
///
/// Threading: one owner thread (the mapping thread); queries are const and may run on
/// another thread only while nothing integrates (the service hands out snapshots).

#include <Eigen/Core>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>

#include "snbv/common/fixed_pool.hpp"
#include "snbv/common/status.hpp"
#include "snbv/mapping/block_hash.hpp"
#include "snbv/mapping/config.hpp"
#include "snbv/mapping/voxel.hpp"

namespace snbv::mapping {

/// Axis-aligned box in the world frame W, metres.
struct Aabb {
  Eigen::Vector3f min_W = Eigen::Vector3f::Zero();
  Eigen::Vector3f max_W = Eigen::Vector3f::Zero();
  [[nodiscard]] bool contains(const Eigen::Vector3f& p_W) const noexcept {
    return (p_W.array() >= min_W.array()).all() && (p_W.array() <= max_W.array()).all();
  }
};

struct BlockHeader {
  GridIndex index;                         ///< block coordinates
  std::array<std::uint64_t, 2> classes{};  ///< bit c set: some voxel was labelled with class c (sticky)
  std::uint32_t last_update_frame = 0;     ///< frame counter of the last integration that touched it
};

struct MapStats {
  std::size_t blocks_in_use = 0;
  std::size_t blocks_capacity = 0;
  std::size_t blocks_high_water = 0;
  std::uint64_t blocks_allocated = 0;  ///< total allocations (including re-use of freed slots)
  std::uint64_t blocks_evicted = 0;    ///< freed by the pool-full policy
  std::uint64_t eviction_passes = 0;
  std::uint64_t blocks_refused = 0;  ///< requests refused: pool full and nothing evictable
  std::uint64_t out_of_grid = 0;     ///< requests for a block outside ±2^20 blocks
};

/// Counts of voxels per state (over allocated blocks; everything else is UNKNOWN).
struct StateCounts {
  std::uint64_t unknown = 0;
  std::uint64_t free = 0;
  std::uint64_t occupied = 0;
  [[nodiscard]] std::uint64_t observed() const noexcept { return free + occupied; }
};

/// One voxel as a query sees it.
struct VoxelView {
  VoxelState state = VoxelState::kUnknown;
  const TsdfVoxel* tsdf = nullptr;    ///< null when the block is not allocated
  const LabelVoxel* label = nullptr;  ///< null when the block is not allocated
};

/// Result of castRay().
struct RayResult {
  bool hit_occupied = false;  ///< stopped at an OCCUPIED voxel
  bool stopped_by_visitor = false;
  GridIndex last_voxel;       ///< last voxel visited (the OCCUPIED one when hit_occupied)
  float last_range_m = 0.0f;  ///< ray parameter at which last_voxel was entered
  std::uint32_t voxels_visited = 0;
};

inline constexpr std::size_t kMaxProtectedRegions = 16;

/// Amanatides–Woo set-up of a walk through voxels of size `voxel_m` from `origin_W` (in
/// voxel `v`) along `dir_W`: per axis the step sign, the ray parameter of the first
/// boundary crossing and the parameter between crossings. Every voxel walk uses this one
/// set-up (the map's, the planner's), so the same float arithmetic gives the same voxels.
struct RaySteps {
  int step[3];
  float t_max[3];
  float t_delta[3];
  [[nodiscard]] static RaySteps start(const Eigen::Vector3f& origin_W, const Eigen::Vector3f& dir_W,
                                      const GridIndex& v, float voxel_m) noexcept {
    RaySteps r{};
    const int idx[3] = {v.x, v.y, v.z};
    for (int a = 0; a < 3; ++a) {
      const float d = dir_W[a];
      if (d > 0.0f) {
        r.step[a] = 1;
        r.t_max[a] = ((static_cast<float>(idx[a]) + 1.0f) * voxel_m - origin_W[a]) / d;
        r.t_delta[a] = voxel_m / d;
      } else if (d < 0.0f) {
        r.step[a] = -1;
        r.t_max[a] = (static_cast<float>(idx[a]) * voxel_m - origin_W[a]) / d;
        r.t_delta[a] = -voxel_m / d;
      } else {
        r.step[a] = 0;
        r.t_max[a] = INFINITY;
        r.t_delta[a] = INFINITY;
      }
    }
    return r;
  }
};

class SemanticTsdfMap {
 public:
  /// Validates `config` and allocates all memory of the map (the only allocation).
  /// Error kInvalidArgument naming the bad setting.
  [[nodiscard]] static Result<std::unique_ptr<SemanticTsdfMap>> create(const MappingConfig& config);
  /// Bytes create() allocates for `config`: voxels of both layers, block headers and pool
  /// lists, hash buckets, eviction scratch (exact up to the allocator's rounding). For a
  /// memory check before create(); a double, so that no configured size can overflow it.
  [[nodiscard]] static double memoryBytes(const MappingConfig& config) noexcept;

  SemanticTsdfMap(const SemanticTsdfMap&) = delete;
  SemanticTsdfMap& operator=(const SemanticTsdfMap&) = delete;
  ~SemanticTsdfMap();

  // --- geometry -------------------------------------------------------------------
  [[nodiscard]] const MappingConfig& config() const noexcept { return config_; }
  [[nodiscard]] float voxelSize() const noexcept { return voxel_size_m_; }
  [[nodiscard]] int blockVoxels() const noexcept { return n_; }
  [[nodiscard]] int voxelsPerBlock() const noexcept { return n_ * n_ * n_; }
  [[nodiscard]] float blockSize() const noexcept { return block_size_m_; }
  [[nodiscard]] float truncation() const noexcept { return truncation_m_; }
  [[nodiscard]] const StateThresholds& thresholds() const noexcept { return thresholds_; }

  /// Global voxel index containing p_W (floor(p / voxel size)).
  [[nodiscard]] GridIndex voxelIndexOf(const Eigen::Vector3f& p_W) const noexcept {
    return {floorToInt(p_W.x() * inv_voxel_size_), floorToInt(p_W.y() * inv_voxel_size_),
            floorToInt(p_W.z() * inv_voxel_size_)};
  }
  /// Centre of a global voxel, W, m.
  [[nodiscard]] Eigen::Vector3f voxelCenter(const GridIndex& v) const noexcept {
    return {(static_cast<float>(v.x) + 0.5f) * voxel_size_m_,
            (static_cast<float>(v.y) + 0.5f) * voxel_size_m_,
            (static_cast<float>(v.z) + 0.5f) * voxel_size_m_};
  }
  /// Block holding a global voxel, and the voxel's linear index inside it (x fastest).
  [[nodiscard]] GridIndex blockOfVoxel(const GridIndex& v) const noexcept {
    return {v.x >> shift_, v.y >> shift_, v.z >> shift_};
  }
  [[nodiscard]] int linearInBlock(const GridIndex& v) const noexcept {
    const int m = n_ - 1;
    return (v.x & m) + n_ * ((v.y & m) + n_ * (v.z & m));
  }

  /// The state rule (voxelState) with this map's thresholds.
  [[nodiscard]] VoxelState stateOf(const TsdfVoxel& v) const noexcept { return voxelState(v, thresholds_); }

  // --- storage (integrators, snapshot) ---------------------------------------------
  /// Slot of an allocated block, kNoSlot if absent. O(1).
  [[nodiscard]] std::uint32_t findBlock(const GridIndex& block) const noexcept { return hash_.find(block); }
  /// Slot of `block`, allocating it (voxels UNKNOWN) if absent. When the pool is full the
  /// eviction policy runs with `vehicle_W` as the reference point; kNoSlot (counted) if
  /// the block cannot be had. O(1), or O(pool) for an eviction pass. `*created` (if given)
  /// says whether the block was new.
  [[nodiscard]] std::uint32_t allocateBlock(const GridIndex& block, const Eigen::Vector3f& vehicle_W,
                                            bool* created = nullptr) noexcept;
  /// Frees a block (its voxels become UNKNOWN). Precondition: slot is in use.
  void releaseBlock(std::uint32_t slot) noexcept;
  /// Frees every block.
  void clear() noexcept;

  [[nodiscard]] bool slotInUse(std::uint32_t slot) const noexcept { return pool_.isAlive(slot); }
  [[nodiscard]] std::uint32_t slotCapacity() const noexcept {
    return static_cast<std::uint32_t>(pool_.capacity());
  }
  [[nodiscard]] BlockHeader& header(std::uint32_t slot) noexcept { return *pool_.at(slot); }
  [[nodiscard]] const BlockHeader& header(std::uint32_t slot) const noexcept { return *pool_.at(slot); }
  [[nodiscard]] TsdfVoxel* tsdfBlock(std::uint32_t slot) noexcept { return tsdf_.get() + voxelOffset(slot); }
  [[nodiscard]] const TsdfVoxel* tsdfBlock(std::uint32_t slot) const noexcept {
    return tsdf_.get() + voxelOffset(slot);
  }
  [[nodiscard]] LabelVoxel* labelBlock(std::uint32_t slot) noexcept {
    return labels_.get() + voxelOffset(slot);
  }
  [[nodiscard]] const LabelVoxel* labelBlock(std::uint32_t slot) const noexcept {
    return labels_.get() + voxelOffset(slot);
  }

  /// Regions whose blocks are never evicted (at most kMaxProtectedRegions; more →
  /// kInvalidArgument, nothing changed). Replaces the previous set. No allocation.
  [[nodiscard]] Status setProtectedRegions(std::span<const Aabb> regions) noexcept;
  [[nodiscard]] std::span<const Aabb> protectedRegions() const noexcept {
    return {protected_.data(), protected_count_};
  }

  /// Frame counter integrators bump once per integrated frame (block last_update_frame).
  [[nodiscard]] std::uint32_t frameCounter() const noexcept { return frame_counter_; }
  void beginFrame() noexcept {
    ++frame_counter_;
    eviction_exhausted_this_frame_ = false;
  }

  [[nodiscard]] MapStats stats() const noexcept;

  // --- queries (allocation-free, noexcept, O(1) unless stated) ---------------------
  /// The voxel containing p_W: state, and pointers into the layers (null if unallocated).
  [[nodiscard]] VoxelView voxelAt(const Eigen::Vector3f& p_W) const noexcept {
    return voxel(voxelIndexOf(p_W));
  }
  [[nodiscard]] VoxelView voxel(const GridIndex& v) const noexcept;
  [[nodiscard]] VoxelState stateAt(const Eigen::Vector3f& p_W) const noexcept { return voxelAt(p_W).state; }
  /// d_i at p_W, or NaN where the voxel is UNKNOWN.
  [[nodiscard]] float distanceAt(const Eigen::Vector3f& p_W) const noexcept;
  /// Label voxel at p_W; a default LabelVoxel (background, 0 observations) if unallocated.
  [[nodiscard]] LabelVoxel labelAt(const Eigen::Vector3f& p_W) const noexcept;

  /// Amanatides–Woo traversal from origin_W along unit dir_W for max_range_m, visiting
  /// voxels in order and stopping at the first OCCUPIED one (visited, then stop) or when
  /// `visit` returns false. `visit(const GridIndex&, const VoxelView&)` → bool.
  /// Cost: O(voxels crossed), one hash lookup per block crossed. No allocation.
  template <typename Visitor>
  RayResult castRay(const Eigen::Vector3f& origin_W, const Eigen::Vector3f& dir_W, float max_range_m,
                    Visitor&& visit) const noexcept;
  /// castRay without a visitor.
  [[nodiscard]] RayResult castRay(const Eigen::Vector3f& origin_W, const Eigen::Vector3f& dir_W,
                                  float max_range_m) const noexcept {
    return castRay(origin_W, dir_W, max_range_m, [](const GridIndex&, const VoxelView&) { return true; });
  }

  /// Calls fn(const GridIndex& voxel, const TsdfVoxel&, const LabelVoxel&) for every
  /// voxel whose label class is `class_id` and whose label confidence ≥ min_confidence
  /// (any state; callers usually want OCCUPIED ones). Skips blocks that never saw the
  /// class. Cost O(pool capacity + n³ · blocks that saw the class).
  template <typename Fn>
  void forEachVoxelOfClass(ClassId class_id, float min_confidence, Fn&& fn) const noexcept;

  /// Calls fn(std::uint32_t slot) for every allocated block. O(pool capacity).
  template <typename Fn>
  void forEachBlock(Fn&& fn) const noexcept {
    for (std::uint32_t s = 0; s < slotCapacity(); ++s) {
      if (pool_.isAlive(s)) fn(s);
    }
  }

  /// Voxel counts per state over all allocated blocks, O(allocated voxels).
  [[nodiscard]] StateCounts countStates() const noexcept;
  /// The same restricted to voxels whose centre lies in `region` (unallocated voxels in
  /// the region count as UNKNOWN). O(voxels in region).
  [[nodiscard]] StateCounts countStates(const Aabb& region) const noexcept;

  /// Iterates a ray's voxels from origin to max_range without looking at the map (used
  /// by castRay and the reference integrator). `fn(const GridIndex&, float t_enter_m)` → bool.
  template <typename Fn>
  void walkRay(const Eigen::Vector3f& origin_W, const Eigen::Vector3f& dir_W, float max_range_m,
               Fn&& fn) const noexcept;

 private:
  explicit SemanticTsdfMap(const MappingConfig& config);
  static int floorToInt(float x) noexcept { return static_cast<int>(std::floor(x)); }
  [[nodiscard]] std::size_t voxelOffset(std::uint32_t slot) const noexcept {
    return static_cast<std::size_t>(slot) * static_cast<std::size_t>(voxels_per_block_);
  }
  [[nodiscard]] bool evictFor(const Eigen::Vector3f& vehicle_W) noexcept;
  [[nodiscard]] bool isProtected(const GridIndex& block) const noexcept;

  MappingConfig config_;
  int n_;
  int shift_;
  int voxels_per_block_;
  float voxel_size_m_;
  float inv_voxel_size_;
  float block_size_m_;
  float truncation_m_;
  StateThresholds thresholds_;

  FixedPool<BlockHeader> pool_;
  BlockHash hash_;
  std::unique_ptr<TsdfVoxel[]> tsdf_;
  std::unique_ptr<LabelVoxel[]> labels_;
  struct EvictCandidate {
    float distance_sq;
    std::uint32_t slot;
  };
  std::unique_ptr<EvictCandidate[]> evict_scratch_;

  std::array<Aabb, kMaxProtectedRegions> protected_{};
  std::size_t protected_count_ = 0;
  std::uint32_t frame_counter_ = 0;
  bool eviction_exhausted_this_frame_ = false;
  MapStats counters_;
};

// ----------------------------------------------------------------------------------
// Inline templates.

template <typename Fn>
void SemanticTsdfMap::walkRay(const Eigen::Vector3f& origin_W, const Eigen::Vector3f& dir_W,
                              float max_range_m, Fn&& fn) const noexcept {
  if (!(max_range_m >= 0.0f) || !origin_W.allFinite() || !dir_W.allFinite()) return;
  GridIndex v = voxelIndexOf(origin_W);
  RaySteps r = RaySteps::start(origin_W, dir_W, v, voxel_size_m_);
  int* step = r.step;
  float* t_max = r.t_max;
  const float* t_delta = r.t_delta;
  float t = 0.0f;
  for (;;) {
    if (!fn(static_cast<const GridIndex&>(v), t)) return;
    int a = 0;
    if (t_max[1] < t_max[a]) a = 1;
    if (t_max[2] < t_max[a]) a = 2;
    t = t_max[a];
    if (!(t <= max_range_m)) return;
    t_max[a] += t_delta[a];
    if (a == 0)
      v.x += step[0];
    else if (a == 1)
      v.y += step[1];
    else
      v.z += step[2];
  }
}

template <typename Visitor>
RayResult SemanticTsdfMap::castRay(const Eigen::Vector3f& origin_W, const Eigen::Vector3f& dir_W,
                                   float max_range_m, Visitor&& visit) const noexcept {
  RayResult result;
  GridIndex cached_block{INT32_MIN, INT32_MIN, INT32_MIN};
  std::uint32_t cached_slot = kNoSlot;
  walkRay(origin_W, dir_W, max_range_m, [&](const GridIndex& v, float t) {
    const GridIndex b = blockOfVoxel(v);
    if (!(b == cached_block)) {
      cached_block = b;
      cached_slot = hash_.find(b);
    }
    VoxelView view;
    if (cached_slot != kNoSlot) {
      const int i = linearInBlock(v);
      view.tsdf = tsdfBlock(cached_slot) + i;
      view.label = labelBlock(cached_slot) + i;
      view.state = stateOf(*view.tsdf);
    }
    result.last_voxel = v;
    result.last_range_m = t;
    ++result.voxels_visited;
    if (!visit(v, static_cast<const VoxelView&>(view))) {
      result.stopped_by_visitor = true;
      return false;
    }
    if (view.state == VoxelState::kOccupied) {
      result.hit_occupied = true;
      return false;
    }
    return true;
  });
  return result;
}

template <typename Fn>
void SemanticTsdfMap::forEachVoxelOfClass(ClassId class_id, float min_confidence, Fn&& fn) const noexcept {
  if (class_id >= 128) return;
  const std::uint64_t bit = std::uint64_t{1} << (class_id & 63);
  const int word = class_id >> 6;
  for (std::uint32_t s = 0; s < slotCapacity(); ++s) {
    if (!pool_.isAlive(s)) continue;
    const BlockHeader& h = header(s);
    if ((h.classes[static_cast<std::size_t>(word)] & bit) == 0) continue;
    const TsdfVoxel* t = tsdfBlock(s);
    const LabelVoxel* l = labelBlock(s);
    for (int i = 0; i < voxels_per_block_; ++i) {
      if (l[i].class_id != class_id || l[i].observations == 0 || l[i].confidence() < min_confidence) continue;
      const int x = i % n_;
      const int y = (i / n_) % n_;
      const int z = i / (n_ * n_);
      const GridIndex v{h.index.x * n_ + x, h.index.y * n_ + y, h.index.z * n_ + z};
      fn(static_cast<const GridIndex&>(v), t[i], l[i]);
    }
  }
}

}  // namespace snbv::mapping
