#pragma once
/// Map parameters (paper §3.2; voxblox / voxblox++ layers). Plain data; schema in
/// config_schema.hpp.

#include <cstdint>

namespace snbv {

struct MappingConfig {
  double voxel_size_m = 0.10;            ///< edge of one voxel (the paper's single resolution)
  int block_voxels = 8;                  ///< n: a block holds n³ voxels
  std::int64_t pool_blocks = 32768;      ///< blocks preallocated at start-up (fixed memory)
  double truncation_voxels = 3.0;        ///< TSDF truncation distance τ, in voxels
  double occupied_band_voxels = 1.0;     ///< |d| below this (in voxels) is OCCUPIED
  bool occupied_behind_surface = false;  ///< OCCUPIED also for d ≤ −band (see README: grazing views)
  double min_weight = 1e-4;              ///< w_min: below it a voxel is UNKNOWN
  double max_weight = 1e4;               ///< weight cap (keeps the map adaptable)
  double evict_distance_m = 12.0;        ///< pool full: blocks farther than this may be evicted
  std::int64_t evict_batch_blocks = 64;  ///< pool full: at most this many blocks freed per eviction pass
  double min_range_m = 0.1;              ///< depth readings (z, m) below this are skipped and counted
  double max_range_m = 5.0;              ///< depth readings (z, m) beyond this place no surface (counted)
  /// A finite reading beyond max_range_m still clears the voxels in front of max_range_m
  /// along its pixel to FREE (voxblox's allow_clear with max_ray_length): a wall 8 m away
  /// shows the first 5 m are empty. false: such readings are skipped.
  bool clear_beyond_range = true;
  bool use_weight_dropoff = true;  ///< voxblox: weight falls linearly behind the surface
  int max_image_width_px = 1280;   ///< larger depth frames are rejected (scratch sized for this)
  int max_image_height_px = 800;   ///< larger depth frames are rejected
};

}  // namespace snbv
