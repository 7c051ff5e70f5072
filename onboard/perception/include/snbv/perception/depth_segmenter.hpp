#pragma once
/// Depth segmentation into convex segments (paper §3.2; Furrer et al. 2018, as used by
/// voxblox++, Grinvald et al. 2019). Per frame:
///   1. invalid readings (0, NaN, ±Inf, < min_range, > max_range) get no segment;
///   2. depth edges: 4-neighbours i, j with |z_i − z_j| > r·min(z_i, z_j);
///   3. normals n from central differences of the back-projected points (one-sided at
///      depth edges), box-averaged, oriented towards the camera (n·p < 0);
///   4. concave edges: pixel pairs i, j = i + s along rows and columns whose normals turn
///      towards each other ((n_j − n_i)·(p_j − p_i) < 0) by more than θ (n_i·n_j < cos θ);
///      convex folds stay inside a segment;
///   5. 4-connected components of the remaining pixels (OpenCV), small ones dropped, then
///      segments grown into edge pixels of consistent depth.
/// The implementation (OpenCV core + imgproc) stays behind this header.
///
/// Memory: all buffers (about 74 bytes per pixel, 30 MB at 848×480) are allocated once in
/// the constructor for the configured image size. Per frame, only OpenCV's connected
/// components allocates, inside the call: its label-equivalence table (≈ 2 bytes per pixel)
/// and a few small blocks — see README and the test that bounds it. One thread at a time.

#include <cstddef>
#include <cstdint>
#include <memory>

#include "snbv/common/status.hpp"
#include "snbv/msgs/frames.hpp"
#include "snbv/perception/config.hpp"

namespace snbv {

inline constexpr std::int32_t kNoSegment = 0;

/// The last frame's segmentation: a view into the segmenter's buffers, valid until the
/// next segment() call or the segmenter's destruction.
struct SegmentImage {
  int width_px = 0;
  int height_px = 0;
  const std::int32_t* segment = nullptr;  ///< per pixel: kNoSegment or 1..segment_count
  const float* depth_m = nullptr;         ///< per pixel: the valid depth (m), 0 where invalid
  int segment_count = 0;
};

/// What happened to the last frame (all counts in pixels unless named otherwise).
struct SegmentationFrameStats {
  std::uint32_t invalid_depth_px = 0;        ///< no reading, NaN/Inf, negative or out of range
  std::uint32_t depth_edge_px = 0;           ///< marked by a depth discontinuity
  std::uint32_t concave_edge_px = 0;         ///< marked by a concave fold (and no depth edge)
  std::uint32_t grown_px = 0;                ///< edge pixels given to a segment by growth
  std::uint32_t unsegmented_valid_px = 0;    ///< valid depth but no segment in the end
  std::uint32_t segments = 0;                ///< segments kept
  std::uint32_t segments_small = 0;          ///< components below min_segment_px (dropped)
  std::uint32_t segments_over_capacity = 0;  ///< components beyond max_segments (dropped)
};

/// Counters since construction.
struct SegmentationStats {
  std::uint64_t frames = 0;           ///< frames segmented
  std::uint64_t rejected_frames = 0;  ///< wrong size, bad intrinsics, null data
  std::uint64_t internal_errors = 0;  ///< OpenCV threw (caught; frame not segmented)
  std::uint64_t invalid_depth_px = 0;
  std::uint64_t segments_over_capacity = 0;
};

/// Process-wide: the number of threads OpenCV's parallel loops may use (cv::setNumThreads;
/// 1 = run on the calling thread only, 0 or less = OpenCV's default, one per core).
/// OpenCV's connected components otherwise starts a worker thread that competes with the
/// planner for the cores. Call once at start-up, where the threads are created, before any
/// frame is segmented; not thread-safe. Returns the previous setting.
int setOpenCvThreads(int threads) noexcept;

class DepthSegmenter {
 public:
  /// Allocates every buffer for camera.depth_width_px × camera.depth_height_px.
  /// Precondition: both configs satisfy their schemas (config_schema.hpp).
  DepthSegmenter(const CameraConfig& camera, const DepthSegmentationConfig& config);
  ~DepthSegmenter();
  DepthSegmenter(const DepthSegmenter&) = delete;
  DepthSegmenter& operator=(const DepthSegmenter&) = delete;

  /// Segments one depth image. kInvalidArgument (counted, previous result kept) when the
  /// image is not the configured size, its intrinsics are not finite/positive or its data
  /// is null; kInternal (counted) if OpenCV throws. Cost: O(pixels), a few ms at 848×480.
  [[nodiscard]] Status segment(const DepthImage& depth) noexcept;

  /// The last successful frame's segments (empty before the first).
  [[nodiscard]] SegmentImage segments() const noexcept;
  [[nodiscard]] const SegmentationFrameStats& lastFrame() const noexcept;
  [[nodiscard]] const SegmentationStats& stats() const noexcept;

  /// Per-pixel camera-facing unit normals (x, y, z interleaved) of the last frame, zero
  /// where undefined. For tests and debugging images.
  [[nodiscard]] const float* normals() const noexcept;

  /// Bytes of the buffers allocated in the constructor (the module's fixed footprint).
  [[nodiscard]] std::size_t bufferBytes() const noexcept;

  [[nodiscard]] int widthPx() const noexcept;
  [[nodiscard]] int heightPx() const noexcept;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace snbv
