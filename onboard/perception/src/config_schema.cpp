#include "snbv/perception/config_schema.hpp"

namespace snbv {

const config::TypedSection<CameraConfig>& cameraSchema() {
  static const auto schema = [] {
    config::TypedSection<CameraConfig> s("camera", "Depth and RGB camera geometry (paper, Table 1)");
    s.add("depth_width_px", &CameraConfig::depth_width_px)
        .range(16, 4096)
        .unit("px")
        .doc("Depth image width");
    s.add("depth_height_px", &CameraConfig::depth_height_px)
        .range(16, 4096)
        .unit("px")
        .doc("Depth image height");
    s.add("depth_hfov_deg", &CameraConfig::depth_hfov_deg)
        .range(10, 170)
        .unit("deg")
        .doc("Depth horizontal FOV");
    s.add("depth_vfov_deg", &CameraConfig::depth_vfov_deg)
        .range(10, 170)
        .unit("deg")
        .doc("Depth vertical FOV");
    s.add("rgb_hfov_deg", &CameraConfig::rgb_hfov_deg)
        .range(10, 170)
        .unit("deg")
        .doc("RGB horizontal FOV (labels)");
    s.add("rgb_vfov_deg", &CameraConfig::rgb_vfov_deg)
        .range(10, 170)
        .unit("deg")
        .doc("RGB vertical FOV (labels)");
    s.add("min_range_m", &CameraConfig::min_range_m)
        .range(0.0, 2.0)
        .unit("m")
        .doc("Nearer depth readings are discarded");
    s.add("max_range_m", &CameraConfig::max_range_m)
        .range(0.5, 20.0)
        .unit("m")
        .doc("Ray length; farther readings are discarded");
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
    s.add("depth_discontinuity_ratio", &C::depth_discontinuity_ratio)
        .range(0.001, 1.0)
        .doc("Neighbouring pixels split by a depth edge when abs(z_i - z_j) > ratio * min(z_i, z_j)");
    s.add("normal_step_px", &C::normal_step_px)
        .range(1, 8)
        .unit("px")
        .doc("Half-baseline of the central differences that give surface normals");
    s.add("normal_smoothing_px", &C::normal_smoothing_px)
        .range(1, 31)
        .unit("px")
        .doc("Odd box window over which normals are averaged (1 = off)");
    s.add("convexity_step_px", &C::convexity_step_px)
        .range(1, 8)
        .unit("px")
        .doc("Distance along rows and columns of the pixel pairs compared in the convexity test");
    s.add("concave_edge_angle_deg", &C::concave_edge_angle_deg)
        .range(1.0, 89.0)
        .unit("deg")
        .doc("A concave fold whose normals turn by more than this is a segment edge");
    s.add("concavity_tolerance", &C::concavity_tolerance)
        .range(0.0, 0.9)
        .doc(
            "Fold counts as concave when dot(n_j - n_i, p_j - p_i) < -tol * norm(n_j - n_i) * norm(p_j - "
            "p_i)");
    s.add("min_segment_px", &C::min_segment_px)
        .range(1, 100000)
        .unit("px")
        .doc("Smaller segments are dropped (their pixels carry no label evidence)");
    s.add("max_segments", &C::max_segments)
        .range(1, 65535)
        .doc("Segments kept per frame; further ones are dropped and counted");
    s.add("edge_growth_passes", &C::edge_growth_passes)
        .range(0, 16)
        .doc("Passes growing segments into edge pixels of consistent depth");
    s.addCheck("normal_smoothing_px", "normal_smoothing_px is odd", [](const C& c) {
      return c.normal_smoothing_px % 2 == 1 ? std::string() : std::string("normal_smoothing_px is even");
    });
    return s;
  }();
  return schema;
}

const config::TypedSection<SemanticAssociationConfig>& semanticAssociationSchema() {
  static const auto schema = [] {
    using C = SemanticAssociationConfig;
    config::TypedSection<C> s("association", "Mask/segment association and the global instance table");
    s.add("min_overlap_fraction", &C::min_overlap_fraction)
        .range(0.01, 1.0)
        .doc("Share of a segment's RGB-seen pixels the best mask must cover to label it");
    s.add("min_map_overlap_fraction", &C::min_map_overlap_fraction)
        .range(0.01, 1.0)
        .doc("Share of a mask's segment pixels that must predict a global instance to continue it");
    s.add("instance_capacity", &C::instance_capacity)
        .range(1, 65534)
        .doc("Global instances the table holds (ids 1..capacity); exhaustion is counted");
    return s;
  }();
  return schema;
}

const config::TypedSection<PerceptionConfig>& perceptionSchema() {
  static const auto schema = [] {
    config::TypedSection<PerceptionConfig> s("perception", "Camera model and instance-mask intake");
    s.addSection("camera", &PerceptionConfig::camera, cameraSchema());
    s.add("min_mask_score", &PerceptionConfig::min_mask_score)
        .range(0.0, 1.0)
        .doc("Instance masks scoring below this are ignored");
    s.add("max_rgb_depth_skew_s", &PerceptionConfig::max_rgb_depth_skew_s)
        .range(0.0, 1.0)
        .unit("s")
        .doc("Masks stamped further than this from the depth image are rejected with the frame");
    s.addSection("segmentation", &PerceptionConfig::segmentation, depthSegmentationSchema());
    s.addSection("association", &PerceptionConfig::association, semanticAssociationSchema());
    return s;
  }();
  return schema;
}

}  // namespace snbv
