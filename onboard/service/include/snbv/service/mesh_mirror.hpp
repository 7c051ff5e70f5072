#pragma once
/// The telemetry thread's copy of the map for the mesh, so that the mesh is built outside
/// the map lock (used by the service's telemetry thread).
///
/// sync() copies, under the caller's map lock, the blocks that changed since the last
/// completed pass (BlockHeader::last_update_frame) into a map of its own, at most
/// `blocks_per_hold` block copies per call: the lock is held for a bounded time (each
/// copy is n³ voxels of both layers, ~8 kB for n = 8). Calls resume where the previous
/// one stopped; when a pass has gone through every block, blocks the map no longer holds
/// (evicted) are dropped from the copy. build() then meshes the copy a few blocks per
/// call, without any lock, into a mesh whose vectors are reused (no allocation once they
/// have grown to the mesh's size). Telemetry thread only; memory fixed at create().

#include <cstdint>
#include <memory>

#include "snbv/common/status.hpp"
#include "snbv/mapping/map.hpp"
#include "snbv/mapping/mesh.hpp"

namespace snbv {

class MeshMirror {
 public:
  /// A copy with room for `max_blocks` blocks of `config`'s geometry (max_blocks · n³ ·
  /// 16 B). kInvalidArgument from the map's checks.
  [[nodiscard]] static Result<std::unique_ptr<MeshMirror>> create(const MappingConfig& config,
                                                                  int max_blocks);

  /// One step of the copy pass; `map` must not change during the call (map lock held).
  /// Copies at most `blocks_per_hold` blocks; true when the pass is complete (the copy
  /// equals the map as of the pass, up to `max_blocks`). O(pool capacity) slot scan per
  /// pass plus the copies; no allocation.
  [[nodiscard]] bool sync(const mapping::SemanticTsdfMap& map, int blocks_per_hold) noexcept;

  /// Meshes the next `max_blocks` blocks of the copy (appendBlockMesh) into mesh();
  /// true when every block is meshed. The first call after a completed sync() starts a
  /// new mesh. No lock needed: only sync() changes the copy.
  [[nodiscard]] bool build(int max_blocks);

  [[nodiscard]] const mapping::Mesh& mesh() const noexcept { return mesh_; }
  /// Blocks not copied because the copy was full (over all passes).
  [[nodiscard]] std::uint64_t blocksTruncated() const noexcept { return truncated_; }
  [[nodiscard]] std::size_t blocksInUse() const noexcept { return copy_->stats().blocks_in_use; }

 private:
  explicit MeshMirror(std::unique_ptr<mapping::SemanticTsdfMap> copy) noexcept : copy_(std::move(copy)) {}

  std::unique_ptr<mapping::SemanticTsdfMap> copy_;
  mapping::Mesh mesh_;
  std::uint32_t scan_slot_ = 0;     ///< next source slot of the running pass
  std::int64_t synced_frame_ = -1;  ///< blocks updated up to this frame are in the copy
  std::int64_t pass_frame_ = -1;    ///< the map's frame counter when the pass began
  bool pass_running_ = false;
  std::uint32_t build_slot_ = 0;  ///< next copy slot to mesh
  bool build_running_ = false;
  std::uint64_t truncated_ = 0;
};

}  // namespace snbv
