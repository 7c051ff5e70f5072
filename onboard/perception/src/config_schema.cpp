#include "snbv/perception/config_schema.hpp"

namespace snbv {

const config::TypedSection<CameraConfig>& cameraSchema() {
  static const auto schema = [] {
    config::TypedSection<CameraConfig> s("camera", "Depth and RGB camera geometry (paper, Table 1)");
    s.add("depth_width_px", &CameraConfig::depth_width_px).range(16, 4096).unit("px").doc("Depth image width");
    s.add("depth_height_px", &CameraConfig::depth_height_px).range(16, 4096).unit("px").doc("Depth image height");
    s.add("depth_hfov_deg", &CameraConfig::depth_hfov_deg).range(10, 170).unit("deg").doc("Depth horizontal FOV");
    s.add("depth_vfov_deg", &CameraConfig::depth_vfov_deg).range(10, 170).unit("deg").doc("Depth vertical FOV");
    s.add("rgb_hfov_deg", &CameraConfig::rgb_hfov_deg).range(10, 170).unit("deg").doc("RGB horizontal FOV (labels)");
    s.add("rgb_vfov_deg", &CameraConfig::rgb_vfov_deg).range(10, 170).unit("deg").doc("RGB vertical FOV (labels)");
    s.add("min_range_m", &CameraConfig::min_range_m).range(0.0, 2.0).unit("m").doc("Nearer depth readings are discarded");
    s.add("max_range_m", &CameraConfig::max_range_m).range(0.5, 20.0).unit("m").doc("Ray length; farther readings are discarded");
    s.addCheck("rgb_hfov_deg", "RGB field of view within the depth field of view", [](const CameraConfig& c) {
      return c.rgb_hfov_deg <= c.depth_hfov_deg && c.rgb_vfov_deg <= c.depth_vfov_deg
                 ? std::string()
                 : std::string("RGB field of view is wider than the depth field of view");
    });
    s.addCheck("min_range_m", "min_range_m below max_range_m", [](const CameraConfig& c) {
      return c.min_range_m < c.max_range_m ? std::string() : std::string("min_range_m is not below max_range_m");
    });
    return s;
  }();
  return schema;
}

const config::TypedSection<PerceptionConfig>& perceptionSchema() {
  static const auto schema = [] {
    config::TypedSection<PerceptionConfig> s("perception", "Camera model and instance-mask intake");
    s.addSection("camera", &PerceptionConfig::camera, cameraSchema());
    s.add("min_mask_score", &PerceptionConfig::min_mask_score).range(0.0, 1.0)
        .doc("Instance masks scoring below this are ignored");
    return s;
  }();
  return schema;
}

}  // namespace snbv
