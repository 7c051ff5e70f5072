#include "snbv/service/mesh_mirror.hpp"

#include <algorithm>

namespace snbv {

Result<std::unique_ptr<MeshMirror>> MeshMirror::create(const MappingConfig& config, int max_blocks) {
  MappingConfig c = config;
  c.pool_blocks = max_blocks;
  auto copy = mapping::SemanticTsdfMap::create(c);
  if (!copy) return Err{copy.error()};
  return std::unique_ptr<MeshMirror>(new MeshMirror(std::move(copy).value()));
}

bool MeshMirror::sync(const mapping::SemanticTsdfMap& map, int blocks_per_hold) noexcept {
  mapping::SemanticTsdfMap& copy = *copy_;
  if (!pass_running_) {
    pass_running_ = true;
    scan_slot_ = 0;
    pass_frame_ = map.frameCounter();
  }
  const auto voxels = static_cast<std::size_t>(map.voxelsPerBlock());
  const std::size_t room = copy.stats().blocks_capacity;
  int copies = 0;
  for (; scan_slot_ < map.slotCapacity() && copies < blocks_per_hold; ++scan_slot_) {
    if (!map.slotInUse(scan_slot_)) continue;
    const mapping::BlockHeader& h = map.header(scan_slot_);
    std::uint32_t dst = copy.findBlock(h.index);
    // Unchanged since the last pass (0: never integrated into, e.g. re-allocated after an
    // eviction or loaded from a snapshot: always copied, it may differ from the copy).
    const bool changed =
        h.last_update_frame == 0 || static_cast<std::int64_t>(h.last_update_frame) > synced_frame_;
    if (dst != mapping::kNoSlot && !changed) continue;
    if (dst == mapping::kNoSlot) {
      if (copy.stats().blocks_in_use >= room) {  // full: never let the copy evict
        ++truncated_;
        continue;
      }
      dst = copy.allocateBlock(h.index, Eigen::Vector3f::Zero());
      if (dst == mapping::kNoSlot) {
        ++truncated_;
        continue;
      }
    }
    copy.header(dst) = h;
    std::copy_n(map.tsdfBlock(scan_slot_), voxels, copy.tsdfBlock(dst));
    std::copy_n(map.labelBlock(scan_slot_), voxels, copy.labelBlock(dst));
    ++copies;
  }
  if (scan_slot_ < map.slotCapacity()) return false;
  // Pass complete: drop what the map no longer holds (evicted, cleared).
  copy.forEachBlock([&](std::uint32_t s) {
    if (map.findBlock(copy.header(s).index) == mapping::kNoSlot) copy.releaseBlock(s);
  });
  synced_frame_ = pass_frame_;
  pass_running_ = false;
  build_running_ = false;
  return true;
}

bool MeshMirror::build(int max_blocks) {
  const mapping::SemanticTsdfMap& copy = *copy_;
  if (!build_running_) {
    build_running_ = true;
    build_slot_ = 0;
    mesh_.clear();
  }
  int meshed = 0;
  for (; build_slot_ < copy.slotCapacity() && meshed < max_blocks; ++build_slot_) {
    if (!copy.slotInUse(build_slot_)) continue;
    mapping::appendBlockMesh(copy, build_slot_, mesh_);
    ++meshed;
  }
  if (build_slot_ < copy.slotCapacity()) return false;
  build_running_ = false;
  return true;
}

}  // namespace snbv
