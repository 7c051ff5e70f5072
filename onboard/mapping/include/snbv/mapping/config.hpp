#pragma once
/// Map parameters (paper §3.2; voxblox / voxblox++ layers). Plain data; schema in
/// config_schema.hpp.

#include <cstdint>

namespace snbv {

struct MappingConfig {
  double voxel_size_m = 0.10;          ///< edge of one voxel (the paper's single resolution)
  int block_voxels = 8;                ///< n: a block holds n³ voxels
  std::int64_t pool_blocks = 32768;    ///< blocks preallocated at start-up (fixed memory)
  double truncation_voxels = 3.0;      ///< TSDF truncation distance τ, in voxels
  double occupied_band_voxels = 1.0;   ///< |d| below this (in voxels) is OCCUPIED
  double min_weight = 1e-4;            ///< w_min: below it a voxel is UNKNOWN
  double max_weight = 1e4;             ///< weight cap (keeps the map adaptable)
  double evict_distance_m = 12.0;      ///< pool full: blocks farther than this may be evicted
};

}  // namespace snbv
