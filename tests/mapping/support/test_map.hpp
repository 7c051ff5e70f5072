#pragma once
// Test support: the mapping configuration and map of the mapping tests.

#include <gtest/gtest.h>

#include <cstdint>
#include <memory>
#include <utility>

#include "snbv/mapping/config.hpp"
#include "snbv/mapping/map.hpp"

namespace snbv::mapping::testing {

/// A map configuration with voxels of `voxel_m` [m] in blocks of `block_voxels`³, a pool of
/// `pool_blocks` blocks and depth frames of at most max_width_px × max_height_px.
inline MappingConfig mapConfig(double voxel_m, std::int64_t pool_blocks, int max_width_px, int max_height_px,
                               int block_voxels = 8) {
  MappingConfig c;
  c.voxel_size_m = voxel_m;
  c.block_voxels = block_voxels;
  c.pool_blocks = pool_blocks;
  c.max_image_width_px = max_width_px;
  c.max_image_height_px = max_height_px;
  return c;
}

/// The map of configuration `c` (a failed test and nullptr if `c` is refused).
inline std::unique_ptr<SemanticTsdfMap> makeMap(const MappingConfig& c) {
  auto m = SemanticTsdfMap::create(c);
  EXPECT_TRUE(m.hasValue());
  return m.hasValue() ? std::move(m).value() : nullptr;
}

}  // namespace snbv::mapping::testing
