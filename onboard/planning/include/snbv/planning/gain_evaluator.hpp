#pragma once
/// Gains of one candidate view b_j on the maps (paper §3.3):
///   Visible(M_o, b_j): UNKNOWN voxels seen through the depth frustum (87°×58°, 5 m);
///   Semantic(M_l, b_j): eq. 5 over the voxels seen through the RGB frustum (68°×42°),
///   split into S_unknown, S_refine, S_surround.
/// A voxel is "seen" when a ray from the view reaches it; rays stop at the first OCCUPIED
/// voxel (which is seen). Rays form a pinhole grid (ray_columns × ray_rows) over the depth
/// frustum; those inside the RGB frustum also carry labels. N_rays(m) is the number of RGB
/// rays reaching m. The camera looks along the body x axis of a level vehicle at yaw ψ.
///
/// `GainEvaluator` is the fast one: it walks the rays through the per-plan PlanningVolume
/// (one byte per voxel, no hashing), dedupes with bitsets over the same cells, and counts
/// N_rays only for the target voxels where rays end. `referenceGain` is the plain one: it
/// casts the same rays through the map itself and keeps a std::map of what it saw; the
/// tests prove the two equal.

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <vector>

#include "snbv/mapping/map.hpp"
#include "snbv/perception/config.hpp"
#include "snbv/planning/config.hpp"
#include "snbv/planning/gain.hpp"
#include "snbv/planning/planning_volume.hpp"
#include "snbv/planning/target_list.hpp"
#include "snbv/planning/trajectory.hpp"

namespace snbv::planning {

/// What a view's gain is computed against.
struct GainContext {
  const PlanningVolume* volume = nullptr;         ///< this plan's snapshot of both maps
  ClassId target_class = kBackgroundClass;        ///< c_tgt-k
  const TargetDistanceField* distance = nullptr;  ///< d to L_tgt (null or empty: d = ∞)
  bool semantic = true;                           ///< compute Semantic (skip in pure search)
  /// Start every ray where the all-FREE bricks along it end: the largest all-FREE cube
  /// around the view (PlanningVolume::freeRadius) is left at once, then a brick walk
  /// (PlanningVolume::freeRunEnd) finds the first brick that is not all FREE; the cells
  /// before it add nothing to any gain, and a ray with only FREE bricks is not walked.
  /// The same voxels are crossed after it, up to float tie-breaking at exact voxel
  /// corners (the tests bound the difference). The planner sets it; the exact comparison
  /// with referenceGain() runs without it.
  bool skip_free_start = false;
  /// The explored space V: UNKNOWN voxels count (Visible, S_unknown) only with keys in
  /// [count_min, count_max] (inclusive), as Bircher et al.'s gain counts only inside the
  /// exploration box. Unknown space below the floor, above the ceiling or behind walls
  /// is never to be seen and must not draw views. Default: everywhere.
  mapping::GridIndex count_min{-(1 << 30), -(1 << 30), -(1 << 30)};
  mapping::GridIndex count_max{1 << 30, 1 << 30, 1 << 30};
  /// The centroid of L_tgt in W (NaN: none). With yaw.face_target, acquisition headings
  /// that gain alike are resolved towards it.
  Eigen::Vector3d target_centre_W{NAN, NAN, NAN};
};

/// The ray grid shared by both evaluators: unit directions in the body frame (FLU).
struct RayGrid {
  std::vector<Eigen::Vector3f> dirs_B;
  std::vector<std::uint8_t> in_rgb;  ///< 1 where the ray lies inside the RGB frustum
  /// What the ray adds to N_rays of eq. 6: its solid angle over the solid angle of the
  /// exact grid's central ray. A pinhole grid's rays crowd towards the frustum's edges
  /// ((1 + u² + v²)^(−3/2) of the centre's solid angle each); counted alike, a voxel at
  /// the edge would reach N_exp nearer than one in the middle and f(m) would draw the
  /// target to the edge of the image. Weighted, N_rays ∝ 1/depth² across the image.
  std::vector<float> ray_weight;
  float max_range_m = 5.0f;
  static RayGrid make(const CameraConfig& camera, const GainConfig& gain);
};

/// The cylindrical panorama the heading choice is made on: `columns` ray columns evenly
/// spaced in azimuth over the whole circle (column c at azimuth c·step_rad from the body
/// x axis), each with `rows` rays at the depth frustum's elevations (pinhole rows at
/// u = 0, the same tan-space spacing as RayGrid's). Ray c·rows + r; rows [rgb_row_begin,
/// rgb_row_end) lie inside the RGB frustum's height.
struct PanoramaGrid {
  RayGrid rays;
  int columns = 0;
  int rows = 0;
  double step_rad = 0.0;
  int rgb_row_begin = 0;
  int rgb_row_end = 0;
  static PanoramaGrid make(const CameraConfig& camera, const YawConfig& yaw);
};

/// Headings a view may take: [center_rad − half_width_rad, center_rad + half_width_rad];
/// a half width of π or more is the whole circle.
struct HeadingWindow {
  double center_rad = 0.0;
  double half_width_rad = 0.0;
};

/// The heading chosen for a view and its score on the panorama (Visible or Semantic).
struct HeadingChoice {
  double yaw_rad = 0.0;
  double score = 0.0;
  std::size_t headings = 0;  ///< candidate headings compared
};

class GainEvaluator {
 public:
  /// Allocates the ray grid, the heading panorama and bitsets for `volume_cells` cells
  /// (PlanningVolume::cellCount).
  GainEvaluator(const CameraConfig& camera, const GainConfig& gain, std::size_t volume_cells,
                const YawConfig& yaw = {});

  /// The heading of largest own gain for a view at `p_W`, among the headings of `window`
  /// spaced yaw.step_deg apart; of a plateau of headings within yaw.near_best of the
  /// largest, its middle (ties: nearest the window's centre). The gain is
  /// Visible over the depth frustum's width when !ctx.semantic (search), Semantic
  /// (S_unknown + S_refine + S_surround) over the RGB frustum's width otherwise.
  /// One pass: the panorama's rays over the window grown by the frustum's width are cast
  /// once (RGB rows only for Semantic), each voxel is counted for the column whose ray
  /// reached it first, and the frustum's width slides over the column sums; N_rays of
  /// eq. 6 is scaled by the exact grid's ray density over the panorama's. Its score is
  /// for comparing headings; evaluate() at the chosen yaw gives the view's gains.
  /// Planner thread; allocation-free; costs about (window + frustum) / frustum ×
  /// yaw.rows / ray_rows × the rays of one evaluate().
  [[nodiscard]] HeadingChoice chooseHeading(const GainContext& ctx, const Eigen::Vector3d& p_W,
                                            const HeadingWindow& window) noexcept;

  /// Gains of the view at `vp`, from the snapshot alone (never the map). Planner thread;
  /// allocation-free; O(rays × voxels per ray): FREE voxels cost one byte load and the
  /// step, UNKNOWN and OCCUPIED ones the bookkeeping.
  [[nodiscard]] NodeGain evaluate(const GainContext& ctx, const Viewpoint& vp) noexcept;

  /// Forget memoised discounts; call whenever L_tgt (and so d) changed.
  void resetDiscounts() noexcept;

  [[nodiscard]] const RayGrid& rays() const noexcept { return rays_; }
  [[nodiscard]] const PanoramaGrid& panorama() const noexcept { return panorama_; }
  [[nodiscard]] std::uint64_t voxelsVisited() const noexcept { return voxels_visited_; }

 private:
  RayGrid rays_;
  PanoramaGrid panorama_;
  GainConfig gain_;
  double depth_hfov_rad_ = 0.0;
  double rgb_hfov_rad_ = 0.0;
  double refine_ray_scale_ = 1.0;               ///< exact grid's rays per solid angle over the panorama's
  std::vector<double> column_score_;            ///< per panorama column: Visible or S_unknown + S_surround
  std::vector<double> heading_score_;           ///< per candidate heading: the frustum's sum
  double near_best_ = 0.05;                     ///< yaw.near_best
  bool face_target_ = false;                    ///< yaw.face_target
  std::vector<std::uint32_t> column_hits_end_;  ///< per column: end of its entries in target_hits_
  struct ColumnHit {
    std::uint32_t cell;
    std::uint32_t column;
    float weight;
  };
  std::vector<ColumnHit> column_hits_;      ///< RGB rays of the panorama ending on target voxels, by cell
  std::vector<std::uint64_t> seen_;         ///< bit per volume cell: reached by any ray
  std::vector<std::uint64_t> seen_rgb_;     ///< bit per volume cell: reached by an RGB ray
  std::vector<std::uint32_t> touched_;      ///< words of seen_ set non-zero by this view
  std::vector<std::uint32_t> touched_rgb_;  ///< words of seen_rgb_ set non-zero by this view
  std::vector<std::uint32_t> target_hits_;  ///< volume cells of target voxels where RGB rays ended
  std::vector<float> target_hit_weight_;    ///< the ray weight of each (RayGrid::ray_weight)
  std::vector<std::uint64_t> hit_order_;    ///< scratch: (cell << 32 | hit index), sorted
  float ray_weight_ = 1.0f;                 ///< weight of the ray being walked
  bool indexed_distance_ = false;           ///< d² read at the volume's cell index
  std::vector<double> discount_1_;          ///< exp(−λ1·c1(d)) memoised by d² (voxel²); NaN = not yet
  std::vector<double> discount_2_;          ///< exp(−λ2·c2(d))
  std::uint64_t voxels_visited_ = 0;

  struct Ray;   ///< one ray's walk state (gain_evaluator.cpp)
  struct Walk;  ///< one view's rays and running sums (gain_evaluator.cpp)
  /// Clears the previous view's marks and sets `w` up for rays of `grid` from `origin` at
  /// `yaw_rad`; false for a non-finite view (nothing seen).
  bool beginView(Walk& w, const RayGrid& grid, const Eigen::Vector3f& origin, double yaw_rad) noexcept;
  /// Walks rays [first, last) of w's grid.
  void walkRays(Walk& w, std::size_t first, std::size_t last) noexcept;
  double refineOfWindow(const PlanningVolume& vol, int first_column, int width, int columns) const noexcept;
  /// The plateau [lo, hi] (heading indices, hi ≥ lo, may exceed `headings` on the circle)
  /// of headings within near_best of the best, and the best itself.
  struct Plateau {
    int best = 0;
    int lo = 0;
    int hi = 0;
    bool whole_circle = false;
  };
  Plateau bestPlateau(int headings, bool circle, int middle) const noexcept;
  bool startRay(Walk& w, Ray& ray) noexcept;
  bool visitCell(Walk& w, std::size_t ui, const int* c, bool rgb, std::uint8_t cell) noexcept;
  template <bool kChecked>
  void walkToEnd(Walk& w, const Ray& ray) noexcept;
  double discountAt(const GainContext& ctx, std::size_t cell, const mapping::GridIndex& key,
                    DiscountCost cost, double lambda, std::vector<double>& memo) const noexcept;
  double discountMiss(const GainContext& ctx, std::size_t cell, const mapping::GridIndex& key,
                      DiscountCost cost, double lambda, std::vector<double>& memo) const noexcept;
};

/// Plain reference of GainEvaluator::evaluate: the same rays cast through the map itself
/// (SemanticTsdfMap::castRay), std::map bookkeeping; `ctx.volume` is not used.
[[nodiscard]] NodeGain referenceGain(const mapping::SemanticTsdfMap& map, const GainContext& ctx,
                                     const RayGrid& rays, const GainConfig& gain, const Viewpoint& vp);

}  // namespace snbv::planning
