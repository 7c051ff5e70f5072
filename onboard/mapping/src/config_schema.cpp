#include "snbv/mapping/config_schema.hpp"

#include <string>

namespace snbv {

const config::TypedSection<MappingConfig>& mappingSchema() {
  static const auto schema = [] {
    config::TypedSection<MappingConfig> s("mapping", "Occupancy TSDF and labelled TSDF maps");
    SNBV_CONFIG_ENTRIES(s, SNBV_MAPPING_KEYS);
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
