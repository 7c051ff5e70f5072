#pragma once
/// Camera geometry shared by perception, mapping and planning (paper, Table 1:
/// depth FOV 87°×58°, RGB FOV 68°×42°, ray length 5 m). Plain data; schema in
/// config_schema.hpp.

namespace snbv {

struct CameraConfig {
  int depth_width_px = 848;       ///< depth image width
  int depth_height_px = 480;      ///< depth image height
  double depth_hfov_deg = 87.0;   ///< depth horizontal field of view
  double depth_vfov_deg = 58.0;   ///< depth vertical field of view
  double rgb_hfov_deg = 68.0;     ///< RGB (instance mask) horizontal field of view
  double rgb_vfov_deg = 42.0;     ///< RGB vertical field of view
  double min_range_m = 0.1;       ///< depth readings nearer than this are discarded
  double max_range_m = 5.0;       ///< ray length: readings beyond are discarded
};

struct PerceptionConfig {
  CameraConfig camera;
  double min_mask_score = 0.5;    ///< instance masks scoring below are ignored
};

}  // namespace snbv
