#pragma once
/// Map parameters (paper §3.2; voxblox / voxblox++ layers). Plain data. Each key is
/// declared once, in the table below (snbv/config/keys.hpp); the struct and the schema
/// (config_schema.hpp) come from it.

#include <cstdint>

#include "snbv/config/keys.hpp"

namespace snbv {

/// mapping: occupancy TSDF and labelled TSDF maps over one block grid.
#define SNBV_MAPPING_KEYS(KEY, CHOICE, SECTION)                                                           \
  KEY(double, voxel_size_m, 0.10, .range(0.01, 1.0).unit("m"), "Edge length of one voxel")                \
  KEY(int, block_voxels, 8, .oneOf({"8", "16"}), "n: voxels along one block edge (a block holds n^3)")    \
  KEY(std::int64_t, pool_blocks, 32768, .range(16, 4194304).unit("blocks"),                               \
      "Blocks preallocated at start-up; the map never allocates beyond them")                             \
  KEY(double, truncation_voxels, 3.0, .range(1.0, 10.0).unit("voxels"), "TSDF truncation distance tau")   \
  KEY(double, occupied_band_voxels, 1.0, .range(0.1, 5.0).unit("voxels"),                                 \
      "A voxel with |d| below this band is OCCUPIED")                                                     \
  KEY(bool, occupied_behind_surface, false, ,                                                             \
      "Also classify observed voxels behind the surface (d <= -band) as OCCUPIED; off = the paper's "     \
      "|d| < band rule (README: grazing views)")                                                          \
  KEY(double, min_weight, 1e-4, .range(0.0, 1.0), "w_min: a voxel whose weight is below it is UNKNOWN")   \
  KEY(double, max_weight, 1e4, .range(1.0, 1e6), "Cap on the TSDF weight (keeps the map adaptable)")      \
  KEY(double, evict_distance_m, 12.0, .range(1.0, 1000.0).unit("m"),                                      \
      "When the pool is full, blocks farther than this from the vehicle and outside every protected "     \
      "region may be evicted")                                                                            \
  KEY(std::int64_t, evict_batch_blocks, 64, .range(1, 65536).unit("blocks"),                              \
      "When the pool is full, at most this many of the farthest evictable blocks are freed per pass")     \
  KEY(double, min_range_m, 0.1, .range(0.0, 10.0).unit("m"),                                              \
      "Depth readings closer than this are skipped and counted")                                          \
  KEY(double, max_range_m, 5.0, .range(0.1, 100.0).unit("m"),                                             \
      "Depth readings farther than this place no surface and are counted (the paper's ray length, 5 m)")  \
  KEY(bool, clear_beyond_range, true, ,                                                                   \
      "A finite reading beyond max_range_m clears the voxels in front of max_range_m along its pixel to " \
      "FREE (voxblox allow_clear); false: such readings are skipped")                                     \
  KEY(bool, use_weight_dropoff, true, ,                                                                   \
      "voxblox weight drop-off behind the surface (linear from -1 voxel to -tau)")                        \
  KEY(int, max_image_width_px, 1280, .range(16, 8192).unit("px"),                                         \
      "Widest depth frame accepted; scratch memory is sized for it at start-up")                          \
  KEY(int, max_image_height_px, 800, .range(16, 8192).unit("px"), "Tallest depth frame accepted")

struct MappingConfig {
  SNBV_CONFIG_MEMBERS(SNBV_MAPPING_KEYS)
};

}  // namespace snbv
