#pragma once
/// Depth-frame integration into SemanticTsdfMap (paper §3.2–3.3): free space carved up
/// to the measured surface, the surface band fused with voxblox's weighting, labels fused
/// voxblox++-style where the RGB camera saw.
///
/// Two integrators with the same semantics:
///  - DepthIntegrator (fast, projective, like nvblox on the CPU): for every block of the
///    depth frustum that can hold an update, every voxel centre is projected into the
///    image and updated from that pixel's depth. Used on the vehicle.
///  - ReferenceIntegrator (plain, per-pixel ray casting through voxels, Amanatides–Woo
///    from the camera to the surface + τ). Slow; the yardstick the tests compare against.
///
/// Per-voxel update (both): sdf = distance along the viewing ray from the voxel centre
/// to the measured surface (projective); voxels with sdf < −τ are untouched. Weight of a
/// reading of depth z: w = 1/z² (voxblox), times voxblox's linear drop-off
/// (τ + sdf)/(τ − ε), ε = one voxel, for sdf < −ε. Distance: running weighted mean of
/// min(sdf, τ) (the quadratic-error-aware update of Schmid et al. 2020 on voxblox);
/// weight capped at max_weight. Labels: for |sdf| < τ and a pixel the RGB camera saw,
/// l_i keeps a net vote count (agree +1, disagree −1, replaced at 0) and observations+1;
/// l_ci = count / observations.
///
/// Bad input: a frame of the wrong size, bad intrinsics (incl. a field of view beyond
/// 170°), a null buffer, a non-finite or
/// non-orthonormal rotation (or non-finite translation) is rejected before the map is
/// touched (kInvalidArgument, counted). Pixels that are NaN/Inf, ≤ 0, closer than
/// min_range_m or beyond max_range_m are skipped and counted.

#include <cstdint>
#include <memory>

#include "snbv/common/status.hpp"
#include "snbv/mapping/map.hpp"
#include "snbv/msgs/frames.hpp"

namespace snbv::mapping {

/// Counters of one frame (FrameReport) and cumulative (IntegrationCounters).
struct FrameReport {
  std::uint64_t pixels_used = 0;
  std::uint64_t pixels_nan_inf = 0;      ///< NaN or ±Inf
  std::uint64_t pixels_nonpositive = 0;  ///< 0 or negative
  std::uint64_t pixels_too_close = 0;    ///< in (0, min_range_m)
  std::uint64_t pixels_over_range = 0;   ///< beyond max_range_m
  std::uint64_t voxel_updates = 0;       ///< TSDF voxel updates made
  std::uint64_t label_updates = 0;       ///< label-voxel updates made
  std::uint64_t label_bad_class =
      0;  ///< label updates whose pixel had a class id outside COCO (→ background)
  std::uint64_t blocks_visited = 0;  ///< blocks whose voxels were projected (fast integrator)
  std::uint64_t blocks_touched = 0;  ///< blocks with at least one update
  std::uint64_t blocks_refused = 0;  ///< blocks the pool could not give (frame partial)
  [[nodiscard]] std::uint64_t pixelsSkipped() const noexcept {
    return pixels_nan_inf + pixels_nonpositive + pixels_too_close + pixels_over_range;
  }
};

struct IntegrationCounters {
  std::uint64_t frames_integrated = 0;
  std::uint64_t frames_partial = 0;       ///< integrated, but some blocks were refused
  std::uint64_t frames_rejected = 0;      ///< all reasons below
  std::uint64_t rejected_size = 0;        ///< width/height ≤ 0 or above the configured maximum
  std::uint64_t rejected_intrinsics = 0;  ///< fx, fy not finite positive, cx, cy not finite, FOV > 170°
  std::uint64_t rejected_buffer = 0;      ///< null depth buffer, or label image of another size / null
  std::uint64_t rejected_pose = 0;        ///< NaN/Inf in T_W_C or rotation not orthonormal
  FrameReport pixels;                     ///< sums over all integrated frames
};

/// Checks a frame before anything is touched; the same rules for both integrators.
/// O(1). kInvalidArgument with a static message naming the problem.
[[nodiscard]] Status validateFrame(const DepthImage& depth, const LabelImage* labels,
                                   const MappingConfig& config) noexcept;

/// Fast projective integrator. Owns per-frame scratch sized at creation from
/// max_image_width_px × max_image_height_px.
class DepthIntegrator {
 public:
  /// Allocates the scratch (the only allocation). `map` must outlive the integrator.
  [[nodiscard]] static Result<std::unique_ptr<DepthIntegrator>> create(SemanticTsdfMap& map);
  ~DepthIntegrator();
  DepthIntegrator(const DepthIntegrator&) = delete;
  DepthIntegrator& operator=(const DepthIntegrator&) = delete;

  /// Fuses one depth frame (and, if `labels` is non-null, its label image, registered to
  /// the depth image) into the map. Mapping thread only. No heap allocation. Cost:
  /// O(pixels + voxels of the frustum's blocks in front of the surface + τ).
  /// Returns ok; kInvalidArgument (frame rejected, map untouched, counted); or
  /// kResourceExhausted (integrated except for blocks the pool could not give, counted).
  [[nodiscard]] Status integrate(const DepthImage& depth, const LabelImage* labels) noexcept;

  [[nodiscard]] const FrameReport& lastFrame() const noexcept { return last_; }
  [[nodiscard]] const IntegrationCounters& counters() const noexcept { return counters_; }

 private:
  explicit DepthIntegrator(SemanticTsdfMap& map);
  struct Scratch;
  SemanticTsdfMap& map_;
  std::unique_ptr<Scratch> scratch_;
  FrameReport last_;
  IntegrationCounters counters_;
};

/// Reference integrator: per valid pixel, one ray from the camera centre through the
/// voxels (Amanatides–Woo) up to the surface + τ. Obviously correct, slow
/// (O(pixels · range / voxel)); for tests and offline checks. No heap allocation.
///
/// Two modes:
///  - kEveryRay: every ray updates every voxel it crosses (voxblox's exact "simple"
///    integrator: no ray dropped; a voxel crossed by k rays gets k updates per frame,
///    sdf = range − (centre − origin)·dir of each ray).
///  - kOwnPixel: a voxel crossed by rays is updated once per frame, by the ray of the
///    pixel its centre projects to (the projective estimator, with the set of observed
///    voxels decided by ray casting). This is the same estimator as DepthIntegrator,
///    computed the slow way: the check that the fast one is implemented right.
class ReferenceIntegrator {
 public:
  enum class Mode : std::uint8_t { kEveryRay, kOwnPixel };
  explicit ReferenceIntegrator(SemanticTsdfMap& map, Mode mode = Mode::kEveryRay) noexcept
      : map_(map), mode_(mode) {}
  /// Same contract as DepthIntegrator::integrate.
  [[nodiscard]] Status integrate(const DepthImage& depth, const LabelImage* labels) noexcept;
  [[nodiscard]] const FrameReport& lastFrame() const noexcept { return last_; }
  [[nodiscard]] const IntegrationCounters& counters() const noexcept { return counters_; }

 private:
  SemanticTsdfMap& map_;
  Mode mode_;
  FrameReport last_;
  IntegrationCounters counters_;
};

}  // namespace snbv::mapping
