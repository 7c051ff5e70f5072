#include "snbv/mapping/config_schema.hpp"

namespace snbv {

const config::TypedSection<MappingConfig>& mappingSchema() {
  static const auto schema = [] {
    config::TypedSection<MappingConfig> s("mapping", "Occupancy TSDF and labelled TSDF maps");
    s.add("voxel_size_m", &MappingConfig::voxel_size_m).range(0.01, 1.0).unit("m")
        .doc("Edge length of one voxel");
    s.add("block_voxels", &MappingConfig::block_voxels).oneOf({"8", "16"})
        .doc("n: voxels along one block edge (a block holds n^3)");
    s.add("pool_blocks", &MappingConfig::pool_blocks).range(16, 4194304).unit("blocks")
        .doc("Blocks preallocated at start-up; the map never allocates beyond them");
    s.add("truncation_voxels", &MappingConfig::truncation_voxels).range(1.0, 10.0).unit("voxels")
        .doc("TSDF truncation distance tau");
    s.add("occupied_band_voxels", &MappingConfig::occupied_band_voxels).range(0.1, 5.0).unit("voxels")
        .doc("A voxel with |d| below this band is OCCUPIED");
    s.add("min_weight", &MappingConfig::min_weight).range(0.0, 1.0)
        .doc("w_min: a voxel whose weight is below it is UNKNOWN");
    s.add("max_weight", &MappingConfig::max_weight).range(1.0, 1e6).doc("Cap on the TSDF weight");
    s.add("evict_distance_m", &MappingConfig::evict_distance_m).range(1.0, 1000.0).unit("m")
        .doc("When the pool is full, blocks farther than this from the vehicle and outside every protected region may be evicted");
    return s;
  }();
  return schema;
}

}  // namespace snbv
