#pragma once
// Builds small maps voxel by voxel for planner tests.
#include <memory>

#include "snbv/mapping/map.hpp"

namespace snbv::testing {

/// The COCO classes the planning tests place: the target (person) and a chair around it.
inline constexpr ClassId kPerson = 1;
inline constexpr ClassId kChair = 57;

inline std::unique_ptr<mapping::SemanticTsdfMap> makeMap(double voxel_m = 0.1, std::int64_t blocks = 4096) {
  MappingConfig c;
  c.voxel_size_m = voxel_m;
  c.pool_blocks = blocks;
  auto m = mapping::SemanticTsdfMap::create(c);
  return m ? std::move(m).value() : nullptr;
}

enum class Fill { kFree, kOccupied };

/// Sets voxel `v` to FREE or OCCUPIED (weight 1) with a label class.
inline void setVoxel(mapping::SemanticTsdfMap& map, const mapping::GridIndex& v, Fill fill,
                     ClassId cls = kBackgroundClass, float weight = 1.0f) {
  const std::uint32_t slot = map.allocateBlock(map.blockOfVoxel(v), map.voxelCenter(v));
  if (slot == mapping::kNoSlot) return;
  const int i = map.linearInBlock(v);
  mapping::TsdfVoxel& t = map.tsdfBlock(slot)[i];
  t.weight = weight;
  t.distance_m = fill == Fill::kOccupied ? 0.0f : map.truncation();
  mapping::LabelVoxel& l = map.labelBlock(slot)[i];
  l.class_id = cls;
  l.instance = cls == kBackgroundClass ? 0 : 1;
  l.label_count = 1;
  l.observations = 1;
  if (cls != kBackgroundClass) {
    map.header(slot).classes[cls >> 6] |= std::uint64_t{1} << (cls & 63);
  }
}

/// Fills the box [lo, hi] (voxel keys, inclusive).
inline void fillBox(mapping::SemanticTsdfMap& map, const mapping::GridIndex& lo, const mapping::GridIndex& hi,
                    Fill fill, ClassId cls = kBackgroundClass) {
  for (int z = lo.z; z <= hi.z; ++z)
    for (int y = lo.y; y <= hi.y; ++y)
      for (int x = lo.x; x <= hi.x; ++x) setVoxel(map, {x, y, z}, fill, cls);
}

}  // namespace snbv::testing
