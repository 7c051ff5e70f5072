#pragma once
/// Camera geometry shared by perception, mapping and planning (paper, Table 1:
/// depth FOV 87°×58°, RGB FOV 68°×42°, ray length 5 m), and the parameters of the
/// image-side semantics (paper §3.2: depth segments overlapped with instance masks, as in
/// Grinvald et al. 2019 / Furrer et al. 2018). Plain data. Each key is declared once, in
/// the tables below (snbv/config/keys.hpp); the structs and the schema
/// (config_schema.hpp) come from them.

#include "snbv/config/keys.hpp"

namespace snbv {

/// perception.camera: depth and RGB camera geometry (paper, Table 1).
#define SNBV_CAMERA_KEYS(KEY, CHOICE, SECTION)                                                     \
  KEY(int, depth_width_px, 848, .range(16, 4096).unit("px"), "Depth image width")                  \
  KEY(int, depth_height_px, 480, .range(16, 4096).unit("px"), "Depth image height")                \
  KEY(double, depth_hfov_deg, 87.0, .range(10, 170).unit("deg"), "Depth horizontal FOV")           \
  KEY(double, depth_vfov_deg, 58.0, .range(10, 170).unit("deg"), "Depth vertical FOV")             \
  KEY(double, rgb_hfov_deg, 68.0, .range(10, 170).unit("deg"), "RGB horizontal FOV (labels)")      \
  KEY(double, rgb_vfov_deg, 42.0, .range(10, 170).unit("deg"), "RGB vertical FOV (labels)")        \
  KEY(double, min_range_m, 0.1, .range(0.0, 2.0).unit("m"), "Nearer depth readings are discarded") \
  KEY(double, max_range_m, 5.0, .range(0.5, 20.0).unit("m"), "Ray length; farther readings are discarded")

struct CameraConfig {
  SNBV_CONFIG_MEMBERS(SNBV_CAMERA_KEYS)
};

/// perception.segmentation: depth segmentation into convex segments (Furrer et al. 2018,
/// voxblox++): edges are depth discontinuities and concave folds; segments are the
/// connected regions between edges.
#define SNBV_DEPTH_SEGMENTATION_KEYS(KEY, CHOICE, SECTION)                                                \
  KEY(double, depth_discontinuity_ratio, 0.03, .range(0.001, 1.0),                                        \
      "Neighbouring pixels split by a depth edge when abs(z_i - z_j) > ratio * min(z_i, z_j)")            \
  KEY(int, normal_step_px, 2, .range(1, 8).unit("px"),                                                    \
      "Half-baseline of the central differences that give surface normals")                               \
  KEY(int, normal_smoothing_px, 5, .range(1, 31).unit("px"),                                              \
      "Odd box window over which normals are averaged (1 = off)")                                         \
  KEY(int, convexity_step_px, 2, .range(1, 8).unit("px"),                                                 \
      "Distance along rows and columns of the pixel pairs compared in the convexity test")                \
  KEY(double, concave_edge_angle_deg, 15.0, .range(1.0, 89.0).unit("deg"),                                \
      "A concave fold whose normals turn by more than this is a segment edge")                            \
  KEY(double, concavity_tolerance, 0.05, .range(0.0, 0.9),                                                \
      "Fold counts as concave when dot(n_j - n_i, p_j - p_i) < -tol * norm(n_j - n_i) * norm(p_j - p_i)") \
  KEY(int, min_segment_px, 20, .range(1, 100000).unit("px"),                                              \
      "Smaller segments are dropped (their pixels carry no label evidence)")                              \
  KEY(int, max_segments, 1024, .range(1, 65535),                                                          \
      "Segments kept per frame; further ones are dropped and counted")                                    \
  KEY(int, edge_growth_passes, 4, .range(0, 16),                                                          \
      "Passes growing segments into edge pixels of consistent depth")

struct DepthSegmentationConfig {
  SNBV_CONFIG_MEMBERS(SNBV_DEPTH_SEGMENTATION_KEYS)
};

/// perception.association: mask ↔ segment association and the global instance table
/// (Grinvald et al. 2019).
#define SNBV_SEMANTIC_ASSOCIATION_KEYS(KEY, CHOICE, SECTION)                                 \
  KEY(double, min_overlap_fraction, 0.5, .range(0.01, 1.0),                                  \
      "Share of a segment's RGB-seen pixels the best mask must cover to label it")           \
  KEY(double, min_map_overlap_fraction, 0.2, .range(0.01, 1.0),                              \
      "Share of a mask's segment pixels that must predict a global instance to continue it") \
  KEY(int, instance_capacity, 1024, .range(1, 65534),                                        \
      "Global instances the table holds (ids 1..capacity); exhaustion is counted")

struct SemanticAssociationConfig {
  SNBV_CONFIG_MEMBERS(SNBV_SEMANTIC_ASSOCIATION_KEYS)
};

/// perception: camera model and instance-mask intake.
#define SNBV_PERCEPTION_KEYS(KEY, CHOICE, SECTION)                                                    \
  SECTION(CameraConfig, camera, {}, cameraSchema())                                                   \
  KEY(double, min_mask_score, 0.5, .range(0.0, 1.0), "Instance masks scoring below this are ignored") \
  KEY(double, max_rgb_depth_skew_s, 0.05, .range(0.0, 1.0).unit("s"),                                 \
      "Masks stamped further than this from the depth image are rejected with the frame")             \
  SECTION(DepthSegmentationConfig, segmentation, {}, depthSegmentationSchema())                       \
  SECTION(SemanticAssociationConfig, association, {}, semanticAssociationSchema())

struct PerceptionConfig {
  SNBV_CONFIG_MEMBERS(SNBV_PERCEPTION_KEYS)
};

}  // namespace snbv
