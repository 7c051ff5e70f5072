#include "snbv/perception/config_schema.hpp"

namespace snbv {

const config::TypedSection<CameraConfig>& cameraSchema() {
  static const auto schema = [] {
    config::TypedSection<CameraConfig> s("camera", "Depth and RGB camera geometry (paper, Table 1)");
    SNBV_CONFIG_ENTRIES(s, SNBV_CAMERA_KEYS);
    s.addCheck("rgb_hfov_deg", "RGB field of view within the depth field of view", [](const CameraConfig& c) {
      return c.rgb_hfov_deg <= c.depth_hfov_deg && c.rgb_vfov_deg <= c.depth_vfov_deg
                 ? std::string()
                 : std::string("RGB field of view is wider than the depth field of view");
    });
    s.addCheck("min_range_m", "min_range_m below max_range_m", [](const CameraConfig& c) {
      return c.min_range_m < c.max_range_m ? std::string()
                                           : std::string("min_range_m is not below max_range_m");
    });
    return s;
  }();
  return schema;
}

const config::TypedSection<DepthSegmentationConfig>& depthSegmentationSchema() {
  static const auto schema = [] {
    using C = DepthSegmentationConfig;
    config::TypedSection<C> s("segmentation",
                              "Depth segmentation into convex segments (depth edges + concave folds)");
    SNBV_CONFIG_ENTRIES(s, SNBV_DEPTH_SEGMENTATION_KEYS);
    s.addCheck("normal_smoothing_px", "normal_smoothing_px is odd", [](const C& c) {
      return c.normal_smoothing_px % 2 == 1 ? std::string() : std::string("normal_smoothing_px is even");
    });
    return s;
  }();
  return schema;
}

SNBV_CONFIG_SCHEMA(semanticAssociationSchema, SemanticAssociationConfig, SNBV_SEMANTIC_ASSOCIATION_KEYS,
                   "association", "Mask/segment association and the global instance table")

SNBV_CONFIG_SCHEMA(perceptionSchema, PerceptionConfig, SNBV_PERCEPTION_KEYS, "perception",
                   "Camera model and instance-mask intake")

}  // namespace snbv
