#pragma once
/// The simulated depth + RGB-label camera: ray casting against the scene (Embree 3,
/// hidden behind this interface), a RealSense-like depth noise model and a segmentation
/// noise model that turns the per-pixel ground-truth instances of the RGB frustum into the
/// instance masks a detector (Mask R-CNN) would give.
///
/// Frames: C is the depth camera's optical frame (x right, y down, z forward); the RGB
/// camera sits at T_C_RGB in C (identity by default: a co-located RGB view). Depth is
/// z-depth in metres; 0 means "no reading" (no hit, out of range, dropout).
///
/// Noise is seeded and counter-based: the value at a pixel depends only on (seed, frame
/// index, pixel), so the same inputs give bit-identical frames in any order.

#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "snbv/common/status.hpp"
#include "snbv/msgs/frames.hpp"
#include "snbv/perception/config.hpp"
#include "snbv/sim_hil/camera_mount.hpp"
#include "snbv/sim_hil/mission_config.hpp"
#include "snbv/sim_hil/scene.hpp"

namespace snbv::sim {

/// RealSense D4xx-like depth noise (Intel's depth-RMS model: σ_z = z²·s / (f·B)).
struct DepthNoiseParams {
  double sigma0_m = 0.0005;          ///< range-independent part of σ_z [m]
  double sigma_per_z2_1pm = 0.0037;  ///< σ_z grows as this × z² (s = 0.08 px, f = 430 px, B = 50 mm) [1/m]
  double quantum_m = 0.001;          ///< depth unit of the output (z16 in mm) [m]
  double grazing_start_deg = 70.0;   ///< incidence angle where dropouts start
  double grazing_end_deg = 86.0;     ///< incidence angle where every reading drops
  double dropout_probability = 0.002;  ///< random isolated dropouts at any angle
};

/// What a detector gets wrong. The clean setting (MissionConfig::noise.segmentation =
/// clean) uses none of it: every visible instance, its true class, score 1, exact borders.
struct SegmentationNoiseParams {
  double miss_probability = 0.1;   ///< per visible instance and frame
  double flip_probability = 0.05;  ///< per detected instance and frame: a wrong class
  int border_px = 2;               ///< each mask is eroded or dilated by up to this many pixels
  double score_mean = 0.85;        ///< detection score ~ N(mean, sigma), clipped to [0.05, 1]
  double score_sigma = 0.08;
  int min_area_px = 40;  ///< smaller masks are not detected
};

struct SimCameraConfig {
  CameraConfig geometry;   ///< resolution, FOVs, ranges (shared with the onboard side)
  int rgb_width_px = 640;  ///< instance-mask image (RealSense colour 640×360 at 68°×42°)
  int rgb_height_px = 360;
  Eigen::Isometry3d T_C_RGB = Eigen::Isometry3d::Identity();
  /// Farthest return the depth sensor gives [m] (a D435 sees walls well beyond the 5 m the
  /// onboard side integrates; the mapper clears free space along those longer readings).
  /// Depth is rendered to max(sensor_range_m, geometry.max_range_m); beyond it, no return.
  double sensor_range_m = 10.0;
  double label_range_m = 10.0;  ///< instances farther than this are not labelled
  NoiseConfig noise;            ///< which models are on (from the mission)
  DepthNoiseParams depth_noise;
  SegmentationNoiseParams segmentation_noise;
  std::uint64_t seed = 1;
  /// Inside the room, meet its shell (walls, floor, ceiling) analytically as the inner box of
  /// the room and ray-cast only the objects: the same image (up to float rounding on the
  /// shell's edges), about a third less BVH traversal. false: every surface through the BVH.
  bool analytic_room = true;
};

/// One rendered frame: owned buffers (sized once by SimCamera::makeFrame) and the views
/// the onboard side consumes. The ground-truth images are privileged (harness only).
struct SimFrame {
  std::vector<float> depth_m;               ///< depth image, noisy when depth noise is on
  std::vector<float> depth_true_m;          ///< the same without noise, dropouts or range limits
  std::vector<std::uint16_t> depth_object;  ///< per depth pixel: scene object index + 1 (0: no hit)
  std::vector<std::uint16_t> rgb_object;    ///< per RGB pixel: object index + 1 (0: no hit / too far)
  std::vector<std::uint8_t> mask_index;     ///< RGB instance masks (what the detector outputs)
  std::array<std::uint16_t, InstanceMasks::kMaxMasks> mask_instance{};  ///< true instance id per mask
  DepthImage depth;                                                     ///< view of depth_m
  InstanceMasks masks;                                                  ///< view of mask_index
  std::uint64_t frame_index = 0;
};

/// Per-frame counters (for the benchmark and the results).
struct SimCameraStats {
  std::uint64_t frames = 0;
  std::uint64_t depth_rays = 0;
  std::uint64_t rgb_rays = 0;
  std::uint64_t masks_truncated = 0;  ///< frames with more than kMaxMasks visible instances
};

class SimCamera {
 public:
  /// Builds the ray-casting scene (BVH) from `scene`, which must outlive the camera.
  /// Fails on an Embree error or a bad configuration. Start-up only (allocates).
  [[nodiscard]] static Result<std::unique_ptr<SimCamera>, std::string> create(const Scene& scene,
                                                                              const SimCameraConfig& config);
  ~SimCamera();
  SimCamera(const SimCamera&) = delete;
  SimCamera& operator=(const SimCamera&) = delete;

  /// A frame with every buffer sized for this camera. Start-up only (allocates).
  [[nodiscard]] SimFrame makeFrame() const;

  /// Renders depth and instance masks seen from T_W_C at `stamp`. `frame.frame_index`
  /// selects the noise draw. One thread at a time per camera; no heap allocation after
  /// makeFrame(); 4.2–7.4 ms per 848×480 depth + 640×360 label frame on one quiet core
  /// without noise, 7.8–9.5 ms with both noise models (snbv_sim_benchmark, shipped scenes).
  /// Fails only on a foreign frame.
  [[nodiscard]] Status render(const Eigen::Isometry3d& T_W_C, TimePoint stamp, SimFrame& frame) noexcept;

  /// Orthographic top-down view of the scene (ceiling excluded): per pixel the height of the
  /// first surface below `top_z_m` [m] (NaN where none) and its object index + 1.
  /// `m_per_px` sets the scale; the image covers the room. Start-up/debug use (allocates).
  void renderTopDown(double m_per_px, std::vector<float>& height_m, std::vector<std::uint16_t>& object,
                     int& width_px, int& height_px) const;

  [[nodiscard]] const PinholeIntrinsics& depthIntrinsics() const noexcept;
  [[nodiscard]] const PinholeIntrinsics& rgbIntrinsics() const noexcept;
  [[nodiscard]] const SimCameraConfig& config() const noexcept;
  [[nodiscard]] const SimCameraStats& stats() const noexcept;

 private:
  struct Impl;
  explicit SimCamera(std::unique_ptr<Impl> impl) noexcept;
  std::unique_ptr<Impl> impl_;
};

/// The camera a mission flies: the onboard camera geometry, the mission's noise settings and
/// seed (MissionConfig::noise, MissionConfig::seed), default noise parameters.
[[nodiscard]] SimCameraConfig cameraConfigFor(const MissionConfig& mission,
                                              const CameraConfig& geometry) noexcept;

/// Intrinsics of an undistorted pinhole camera of `width`×`height` pixels with the given
/// full fields of view (degrees).
[[nodiscard]] PinholeIntrinsics intrinsicsFromFov(int width_px, int height_px, double hfov_deg,
                                                  double vfov_deg) noexcept;

/// Counter-based random numbers: uniform in [0, 1) from (seed, stream, index). Pure.
[[nodiscard]] double hashUniform(std::uint64_t seed, std::uint64_t stream, std::uint64_t index) noexcept;

}  // namespace snbv::sim
