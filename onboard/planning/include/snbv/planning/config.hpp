#pragma once
/// Planner parameters, named after the paper's symbols (§3.3, eqs. 1–7, Algorithm 1),
/// and the vehicle limits of its Table 1. Plain data; schema in config_schema.hpp.

#include <array>
#include <cstdint>

namespace snbv {

struct RrtConfig {
  std::int64_t max_nodes = 120;   ///< tree size bound per plan
  double max_time_s = 0.5;        ///< time bound per plan (anytime: best so far)
  double max_edge_m = 1.0;        ///< RRT* steering distance
  double rewire_radius_m = 1.5;   ///< RRT* neighbourhood radius
  double vehicle_radius_m = 0.3;  ///< clearance kept in observed free space
  bool rewire = true;             ///< RRT* (true) or plain RRT (RH-NBV's tree)
  int turn_candidates = 3;        ///< views at the current position with other yaws (turn in place)
  /// Receding horizon: the best branch is flown node by node until the path flown is at
  /// least this long [m] (always b_1, never past the branch's end); the rest seeds the next
  /// tree. 0: b_1 only (RH-NBV's first edge, which the planner forces for RH-NBV).
  double execute_m = 0.0;
  /// The same in search plans (K = 1) of S-NBV; < 0: execute_m. Search views point
  /// wherever the unknown is, and flying more of a branch per plan makes fewer of them.
  double execute_search_m = -1.0;
  /// Flying a branch of several nodes, consecutive nodes are joined by one straight
  /// segment (the nodes between dropped, so the vehicle does not stop at each of them) when
  /// that segment keeps the clearance and passes within this of every node it drops [m].
  /// 0: stop at every node.
  double straighten_m = 0.3;
  std::int64_t seed = 1;  ///< sampler seed (same seed, same tree)
};

/// The flight volume the tree may use (W, ENU). Given to the vehicle with the mission.
struct BoundsConfig {
  std::array<double, 3> min_m{-5.0, -5.0, 0.3};  ///< lower corner
  std::array<double, 3> max_m{5.0, 5.0, 2.2};    ///< upper corner
};

/// Discount cost c(d) of eq. 5 over the distance d from a voxel to L_tgt.
enum class DiscountCost { kLinear, kQuadratic };  ///< c(d) = d, or c(d) = d²

struct GainConfig {
  double lambda_1 = 1.0;                     ///< λ1: discount on UNKNOWN voxels by c1(d) (eq. 5)
  double lambda_2 = 1.0;                     ///< λ2: discount on non-target OCCUPIED voxels by c2(d)
  DiscountCost c_1 = DiscountCost::kLinear;  ///< c1 of eq. 5
  DiscountCost c_2 = DiscountCost::kLinear;  ///< c2 of eq. 5
  double eta_tgt = 5.0;                      ///< η_tgt: weight of OCCUPIED target voxels (eq. 5)
  double n_exp = 8.0;                        ///< N_exp: expected rays through a voxel (eq. 6)
  double lambda_o = 1.0;                     ///< λ_o: f_o(δ) = 1/(λ_o·δ) (eq. 7)
  double lambda_l = 1.0;                     ///< λ_l: f_l(δ) = 1/(λ_l·δ)
  double min_edge_m = 0.5;                   ///< δ is clamped to at least this (guards δ → 0)
  double count_margin_m =
      0.5;  ///< UNKNOWN counts only within the flight volume grown by this [m] (< 0: everywhere)
  /// The same for S_unknown, i.e. in acquisition plans (K = 0: Visible is not used then,
  /// and in search plans Semantic is not computed); < 0: as count_margin_m.
  double s_unknown_margin_m = -1.0;
  int ray_columns = 48;  ///< rays across the depth frustum's width per node
  int ray_rows = 30;     ///< rays across its height
};

/// The heading of each candidate view (issue: a yaw per view). With `choose` on, every
/// tree node keeps its sampled position but takes the heading that maximises its own gain
/// in the plan's mode (Visible over the depth frustum in search, Semantic over the RGB
/// frustum in acquisition), among the headings reachable on the edge into it within the
/// yaw-rate limit. Off: the sampled, uniformly random yaw (RH-NBV's, and the ablation).
struct YawConfig {
  bool choose = true;     ///< choose each node's heading (false: keep the sampled yaw)
  double step_deg = 5.0;  ///< heading step, and the column spacing of the ray panorama [deg]
  int rows = 10;          ///< ray rows of the panorama across the depth frustum's height
  /// Headings gaining within this fraction of the best form its plateau; the middle of
  /// the plateau is taken (it centres the gain, e.g. a target wholly in view, in the image).
  double near_best = 0.05;
  /// In acquisition, the plateau's heading nearest the bearing to L_tgt's centroid is
  /// taken instead of its middle: of views that gain alike, the one that looks at the target.
  bool face_target = true;
};

struct TerminationConfig {
  double rho = 2.0;                   ///< "far greater": S_surround > ρ·(S_unknown + S_refine)
  int c_thre = 2;                     ///< consecutive plans (where L_tgt did not grow) for which it must hold
  double min_label_confidence = 0.5;  ///< voxels enter L_tgt above this label confidence
  double max_target_extent_m = 4.0;   ///< L_tgt stays within this distance of its seed (compact)
};

struct LimitsConfig {
  double max_velocity_mps = 0.8;                   ///< paper, Table 1
  double max_acceleration_mps2 = 0.8;              ///< paper, Table 1
  double max_yaw_rate_radps = 0.7853981633974483;  ///< π/4, paper, Table 1
  double tracking_margin =
      0.6;  ///< trajectories use this fraction of each limit, leaving room for tracking error
};

/// Which planner flies: the paper's, or one of the two baselines it is compared with.
enum class PlannerKind { kSnbv, kRhNbv, kFrontier };

/// RH-NBV (Bircher et al. 2016): RRT of views, Gain(n_k) = Gain(n_{k−1}) +
/// Visible(ξ_k)·exp(−λ·c(n_k)), c the path length from the root; first edge executed, the
/// best branch kept for the next tree.
struct RhNbvConfig {
  double lambda = 0.5;     ///< λ, the degressive coefficient on path length [1/m]
  double gain_zero = 0.0;  ///< exploration is done when the best branch gain is not above this
};

/// Frontier-based exploration (Yoder & Scherer 2016): frontier voxels (observed FREE next
/// to UNKNOWN) clustered; the nearest reachable view of a large-enough cluster is flown to.
struct FrontierConfig {
  int min_cluster_voxels = 8;         ///< smaller clusters are noise
  double view_distance_m = 1.5;       ///< a view sees a cluster from at most this far
  double max_cluster_extent_m = 1.0;  ///< clusters are split to stay within this of their seed
};

struct PlanningConfig {
  PlannerKind kind = PlannerKind::kSnbv;
  BoundsConfig bounds;
  RrtConfig rrt;
  GainConfig gain;
  YawConfig yaw;
  TerminationConfig termination;
  LimitsConfig limits;
  RhNbvConfig rhnbv;
  FrontierConfig frontier;
  double setpoint_rate_hz = 50.0;  ///< trajectory sampling rate for the control loop
};

}  // namespace snbv
