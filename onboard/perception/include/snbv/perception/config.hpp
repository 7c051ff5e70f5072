#pragma once
/// Camera geometry shared by perception, mapping and planning (paper, Table 1:
/// depth FOV 87°×58°, RGB FOV 68°×42°, ray length 5 m), and the parameters of the
/// image-side semantics (paper §3.2: depth segments overlapped with instance masks, as in
/// Grinvald et al. 2019 / Furrer et al. 2018). Plain data; schema in config_schema.hpp.

namespace snbv {

struct CameraConfig {
  int depth_width_px = 848;      ///< depth image width
  int depth_height_px = 480;     ///< depth image height
  double depth_hfov_deg = 87.0;  ///< depth horizontal field of view
  double depth_vfov_deg = 58.0;  ///< depth vertical field of view
  double rgb_hfov_deg = 68.0;    ///< RGB (instance mask) horizontal field of view
  double rgb_vfov_deg = 42.0;    ///< RGB vertical field of view
  double min_range_m = 0.1;      ///< depth readings nearer than this are discarded
  double max_range_m = 5.0;      ///< ray length: readings beyond are discarded
};

/// Depth segmentation into convex segments (Furrer et al. 2018, voxblox++): edges are depth
/// discontinuities and concave folds; segments are the connected regions between edges.
struct DepthSegmentationConfig {
  /// Neighbouring pixels i, j (4-neighbourhood) are split by a depth edge when
  /// |z_i − z_j| > ratio · min(z_i, z_j). Dimensionless.
  double depth_discontinuity_ratio = 0.03;
  /// Normals from central differences of the back-projected points at ±step pixels.
  int normal_step_px = 2;
  /// Box window (odd, pixels) over which normals are averaged before the convexity test;
  /// 1 = no smoothing.
  int normal_smoothing_px = 5;
  /// Convexity test compares a pixel with its neighbours at this distance along the row
  /// and the column (pixels).
  int convexity_step_px = 2;
  /// A concave fold whose normals turn by more than this angle is a segment edge (deg).
  double concave_edge_angle_deg = 15.0;
  /// Concavity tolerance: the fold between i and j counts as concave when
  /// (n_j − n_i)·(p_j − p_i) < −tolerance · |n_j − n_i| · |p_j − p_i|. Dimensionless.
  double concavity_tolerance = 0.05;
  /// Segments smaller than this many pixels are dropped (their pixels get no segment).
  int min_segment_px = 20;
  /// At most this many segments per frame; further ones are dropped and counted.
  int max_segments = 1024;
  /// Passes that grow segments into unsegmented edge pixels of consistent depth.
  int edge_growth_passes = 4;
};

/// Mask ↔ segment association and the global instance table (Grinvald et al. 2019).
struct SemanticAssociationConfig {
  /// A depth segment takes the mask covering the largest share of its RGB-seen pixels if
  /// that share is at least this fraction. Dimensionless, (0, 1].
  double min_overlap_fraction = 0.5;
  /// A frame's mask continues a global instance when at least this fraction of its
  /// segments' pixels predict that instance from the map (caller-supplied prediction).
  double min_map_overlap_fraction = 0.2;
  /// Global instances the table can hold (ids 1..capacity); exhaustion is counted.
  int instance_capacity = 1024;
};

struct PerceptionConfig {
  CameraConfig camera;
  double min_mask_score = 0.5;  ///< instance masks scoring below are ignored
  /// Instance masks whose stamp differs from the depth image's by more than this are
  /// from another moment: the frame is rejected (s).
  double max_rgb_depth_skew_s = 0.05;
  DepthSegmentationConfig segmentation;
  SemanticAssociationConfig association;
};

}  // namespace snbv
