#include "snbv/mapping/config_schema.hpp"

#include <string>

namespace snbv {

const config::TypedSection<MappingConfig>& mappingSchema() {
  static const auto schema = [] {
    config::TypedSection<MappingConfig> s("mapping", "Occupancy TSDF and labelled TSDF maps");
    s.add("voxel_size_m", &MappingConfig::voxel_size_m)
        .range(0.01, 1.0)
        .unit("m")
        .doc("Edge length of one voxel");
    s.add("block_voxels", &MappingConfig::block_voxels)
        .oneOf({"8", "16"})
        .doc("n: voxels along one block edge (a block holds n^3)");
    s.add("pool_blocks", &MappingConfig::pool_blocks)
        .range(16, 4194304)
        .unit("blocks")
        .doc("Blocks preallocated at start-up; the map never allocates beyond them");
    s.add("truncation_voxels", &MappingConfig::truncation_voxels)
        .range(1.0, 10.0)
        .unit("voxels")
        .doc("TSDF truncation distance tau");
    s.add("occupied_band_voxels", &MappingConfig::occupied_band_voxels)
        .range(0.1, 5.0)
        .unit("voxels")
        .doc("A voxel with |d| below this band is OCCUPIED");
    s.add("occupied_behind_surface", &MappingConfig::occupied_behind_surface)
        .doc(
            "Also classify observed voxels behind the surface (d <= -band) as OCCUPIED; off = the paper's "
            "|d| < band rule");
    s.add("min_weight", &MappingConfig::min_weight)
        .range(0.0, 1.0)
        .doc("w_min: a voxel whose weight is below it is UNKNOWN");
    s.add("max_weight", &MappingConfig::max_weight).range(1.0, 1e6).doc("Cap on the TSDF weight");
    s.add("evict_distance_m", &MappingConfig::evict_distance_m)
        .range(1.0, 1000.0)
        .unit("m")
        .doc(
            "When the pool is full, blocks farther than this from the vehicle and outside every protected "
            "region may be evicted");
    s.add("evict_batch_blocks", &MappingConfig::evict_batch_blocks)
        .range(1, 65536)
        .unit("blocks")
        .doc("When the pool is full, at most this many of the farthest evictable blocks are freed per pass");
    s.add("min_range_m", &MappingConfig::min_range_m)
        .range(0.0, 10.0)
        .unit("m")
        .doc("Depth readings closer than this are skipped and counted");
    s.add("max_range_m", &MappingConfig::max_range_m)
        .range(0.1, 100.0)
        .unit("m")
        .doc(
            "Depth readings farther than this place no surface and are counted (the paper's ray length, 5 "
            "m)");
    s.add("clear_beyond_range", &MappingConfig::clear_beyond_range)
        .doc(
            "A finite reading beyond max_range_m clears the voxels in front of max_range_m along its pixel "
            "to "
            "FREE (voxblox allow_clear); false: such readings are skipped");
    s.add("use_weight_dropoff", &MappingConfig::use_weight_dropoff)
        .doc("voxblox weight drop-off behind the surface (linear from -1 voxel to -tau)");
    s.add("max_image_width_px", &MappingConfig::max_image_width_px)
        .range(16, 8192)
        .unit("px")
        .doc("Widest depth frame accepted; scratch memory is sized for it at start-up");
    s.add("max_image_height_px", &MappingConfig::max_image_height_px)
        .range(16, 8192)
        .unit("px")
        .doc("Tallest depth frame accepted");
    s.addCheck("max_range_m", "max_range_m > min_range_m", [](const MappingConfig& c) {
      return c.max_range_m > c.min_range_m ? std::string()
                                           : std::string("max_range_m must exceed min_range_m");
    });
    s.addCheck("occupied_band_voxels", "occupied_band_voxels <= truncation_voxels",
               [](const MappingConfig& c) {
                 return c.occupied_band_voxels <= c.truncation_voxels
                            ? std::string()
                            : std::string("the occupied band must lie inside the truncation band");
               });
    return s;
  }();
  return schema;
}

}  // namespace snbv
