#pragma once
/// Planner parameters, named after the paper's symbols (§3.3, eqs. 1–7, Algorithm 1),
/// and the vehicle limits of its Table 1. Plain data. Each key is declared once, in the
/// tables below (snbv/config/keys.hpp: type, name, default, allowed values, meaning); the
/// structs and the schema (config_schema.hpp) come from them. Values chosen by a sweep
/// point to the sweep's table in docs/.

#include <cstdint>

#include "snbv/config/keys.hpp"

namespace snbv {

/// rrt: the candidate tree b_1..b_n, RRT* in observed free space.
#define SNBV_RRT_KEYS(KEY, CHOICE, SECTION)                                                               \
  KEY(std::int64_t, max_nodes, 120, .range(2, 100000).unit("nodes"), "Tree size bound per plan")          \
  KEY(double, max_time_s, 0.5, .range(0.001, 30.0).unit("s"), "Time bound per plan")                      \
  KEY(double, max_edge_m, 1.0, .range(0.05, 10.0).unit("m"), "RRT* steering distance")                    \
  KEY(double, rewire_radius_m, 1.5, .range(0.05, 20.0).unit("m"), "RRT* rewiring radius")                 \
  KEY(double, vehicle_radius_m, 0.3, .range(0.05, 2.0).unit("m"),                                         \
      "Clearance kept from anything not observed free")                                                   \
  KEY(bool, rewire, true, , "RRT* rewiring (true) or a plain RRT as in RH-NBV (false)")                   \
  KEY(int, turn_candidates, 3, .range(0, 16).unit("views"),                                               \
      "Candidate views at the current position with evenly spaced other yaws (turning in place)")         \
  KEY(double, execute_m, 0.0, .range(0.0, 100.0).unit("m"),                                               \
      "Receding horizon: fly the best branch node by node until this much path (at least b_1); "          \
      "0 = first edge only (RH-NBV)")                                                                     \
  KEY(double, execute_search_m, -1.0, .range(-1.0, 100.0).unit("m"),                                      \
      "As execute_m, for S-NBV's search plans (K = 1); < 0: execute_m")                                   \
  KEY(double, straighten_m, 0.3, .range(0.0, 10.0).unit("m"),                                             \
      "A flown branch's nodes are joined by one straight segment (no stop at the nodes between) when it " \
      "keeps the clearance and passes within this of every node it drops; 0 = stop at every node")        \
  KEY(std::int64_t, seed, 1, .range(0, 4294967295.0), "Sampler seed: same seed, same tree")

struct RrtConfig {
  SNBV_CONFIG_MEMBERS(SNBV_RRT_KEYS)
};

/// bounds: the flight volume the tree may use (W, ENU). Given to the vehicle with the mission.
#define SNBV_BOUNDS_KEYS(KEY, CHOICE, SECTION)                                                             \
  KEY(config::Doubles<3>, min_m, (config::Doubles<3>{-5.0, -5.0, 0.3}), .range(-1000.0, 1000.0).unit("m"), \
      "Lower corner [x, y, z]")                                                                            \
  KEY(config::Doubles<3>, max_m, (config::Doubles<3>{5.0, 5.0, 2.2}), .range(-1000.0, 1000.0).unit("m"),   \
      "Upper corner [x, y, z]")

struct BoundsConfig {
  SNBV_CONFIG_MEMBERS(SNBV_BOUNDS_KEYS)
};

/// Discount cost c(d) of eq. 5 over the distance d from a voxel to L_tgt.
enum class DiscountCost { kLinear, kQuadratic };  ///< c(d) = d, or c(d) = d²
#define SNBV_DISCOUNT_COST_WORDS \
  ({{"linear", DiscountCost::kLinear}, {"quadratic", DiscountCost::kQuadratic}})

/// gain: Visible(M_o, b) and Semantic(M_l, b), eqs. 1–7.
#define SNBV_GAIN_KEYS(KEY, CHOICE, SECTION)                                                                 \
  KEY(double, lambda_1, 1.0, .range(0.0, 100.0).unit("1/m"),                                                 \
      "lambda_1 in exp(-lambda_1 c1(d)) for UNKNOWN voxels")                                                 \
  KEY(double, lambda_2, 1.0, .range(0.0, 100.0).unit("1/m"),                                                 \
      "lambda_2 in exp(-lambda_2 c2(d)) for non-target OCCUPIED voxels")                                     \
  CHOICE(DiscountCost, c_1, DiscountCost::kLinear, SNBV_DISCOUNT_COST_WORDS, "c1(d) of eq. 5: d or d^2")     \
  CHOICE(DiscountCost, c_2, DiscountCost::kLinear, SNBV_DISCOUNT_COST_WORDS, "c2(d) of eq. 5: d or d^2")     \
  KEY(double, eta_tgt, 5.0, .range(0.0, 1000.0), "eta_tgt: weight of OCCUPIED target-class voxels")          \
  KEY(double, n_exp, 8.0, .range(0.0, 10000.0).unit("rays"), "N_exp: expected rays through a voxel (eq. 6)") \
  KEY(double, lambda_o, 1.0, .range(0.001, 1000.0).unit("1/m"),                                              \
      "lambda_o in f_o(delta) = 1/(lambda_o delta)")                                                         \
  KEY(double, lambda_l, 1.0, .range(0.001, 1000.0).unit("1/m"),                                              \
      "lambda_l in f_l(delta) = 1/(lambda_l delta)")                                                         \
  KEY(int, ray_columns, 48, .range(2, 2000).unit("rays"),                                                    \
      "Rays cast across the depth frustum's width from each candidate view")                                 \
  KEY(int, ray_rows, 30, .range(2, 2000).unit("rays"),                                                       \
      "Rays cast across the depth frustum's height from each candidate view")                                \
  KEY(double, min_edge_m, 0.5, .range(0.001, 10.0).unit("m"),                                                \
      "delta is clamped to at least this (without it 1/(lambda delta) makes hops of a few cm win)")          \
  KEY(double, count_margin_m, 0.5, .range(-1.0, 100.0).unit("m"),                                            \
      "UNKNOWN voxels gain only within the flight volume grown by this (the explored space V); < 0: "        \
      "everywhere")                                                                                          \
  KEY(double, s_unknown_margin_m, -1.0, .range(-1.0, 100.0).unit("m"),                                       \
      "As count_margin_m, for S_unknown (acquisition plans, K = 0); < 0: count_margin_m applies")

struct GainConfig {
  SNBV_CONFIG_MEMBERS(SNBV_GAIN_KEYS)
};

/// yaw: the heading of each candidate view. With `choose` on, every tree node keeps its
/// sampled position but takes the heading that maximises its own gain in the plan's mode
/// (Visible over the depth frustum in search, Semantic over the RGB frustum in
/// acquisition), among the headings reachable on the edge into it within the yaw-rate
/// limit. Off: the sampled, uniformly random yaw (RH-NBV's, and the ablation).
#define SNBV_YAW_KEYS(KEY, CHOICE, SECTION)                                                               \
  KEY(bool, choose, true, ,                                                                               \
      "Each view takes the heading of largest own gain (Visible in search, Semantic in acquisition) "     \
      "reachable on its edge within the yaw-rate limit; false: the sampled random yaw")                   \
  KEY(double, step_deg, 5.0, .range(0.25, 45.0).unit("deg"),                                              \
      "Heading step of the choice and column spacing of the ray panorama it is made on")                  \
  KEY(int, rows, 10, .range(2, 2000).unit("rays"),                                                        \
      "Ray rows of the panorama across the depth frustum's height")                                       \
  KEY(double, near_best, 0.05, .range(0.0, 0.5),                                                          \
      "Headings within this fraction of the best gain form a plateau; its middle is taken (centres the "  \
      "gain in "                                                                                          \
      "the image)")                                                                                       \
  KEY(bool, face_target, true, ,                                                                          \
      "In acquisition, the plateau's heading nearest the bearing to the target's centroid is taken, not " \
      "its middle")

struct YawConfig {
  SNBV_CONFIG_MEMBERS(SNBV_YAW_KEYS)
};

/// termination: acquisition termination (Algorithm 1).
#define SNBV_TERMINATION_KEYS(KEY, CHOICE, SECTION)                                                         \
  KEY(double, rho, 2.0, .range(1.0, 1e6), "'Far greater': S_surround > rho (S_unknown + S_refine)")         \
  KEY(int, c_thre, 2, .range(1, 1000).unit("plans"),                                                        \
      "c_thre: consecutive plans (where L_tgt did not grow) the criterion must hold")                       \
  KEY(double, min_label_confidence, 0.5, .range(0.0, 1.0), "Label confidence a voxel needs to enter L_tgt") \
  KEY(double, max_target_extent_m, 4.0, .range(0.1, 50.0).unit("m"),                                        \
      "L_tgt is kept one compact cluster: no voxel farther than this from its first voxel")

struct TerminationConfig {
  SNBV_CONFIG_MEMBERS(SNBV_TERMINATION_KEYS)
};

/// limits: vehicle limits (paper, Table 1).
#define SNBV_LIMITS_KEYS(KEY, CHOICE, SECTION)                                                       \
  KEY(double, max_velocity_mps, 0.8, .range(0.05, 10.0).unit("m/s"), "Speed limit")                  \
  KEY(double, max_acceleration_mps2, 0.8, .range(0.05, 20.0).unit("m/s^2"), "Acceleration limit")    \
  KEY(double, max_yaw_rate_radps, 0.7853981633974483, .range(0.01, 6.3).unit("rad/s"),               \
      "Yaw-rate limit (pi/4)")                                                                       \
  KEY(double, tracking_margin, 0.6, .range(0.3, 1.0),                                                \
      "Trajectories are planned at this fraction of each limit so that the flown vehicle, with its " \
      "tracking "                                                                                    \
      "error, stays within the limits")

struct LimitsConfig {
  SNBV_CONFIG_MEMBERS(SNBV_LIMITS_KEYS)
};

/// Which planner flies: the paper's, or one of the two baselines it is compared with.
enum class PlannerKind { kSnbv, kRhNbv, kFrontier };

/// rhnbv: RH-NBV (Bircher et al. 2016): RRT of views, Gain(n_k) = Gain(n_{k−1}) +
/// Visible(ξ_k)·exp(−λ·c(n_k)), c the path length from the root; first edge executed, the
/// best branch kept for the next tree.
#define SNBV_RHNBV_KEYS(KEY, CHOICE, SECTION)                                               \
  KEY(double, lambda, 0.5, .range(0.0, 100.0).unit("1/m"),                                  \
      "lambda in Gain(n_k) = Gain(n_k-1) + Visible exp(-lambda c(n_k)), c the path length") \
  KEY(double, gain_zero, 0.0, .range(0.0, 1e9), "Exploration ends when no branch gains more")

struct RhNbvConfig {
  SNBV_CONFIG_MEMBERS(SNBV_RHNBV_KEYS)
};

/// frontier: frontier-based exploration (Yoder & Scherer 2016): frontier voxels (observed
/// FREE next to UNKNOWN) clustered; the nearest reachable view of a large-enough cluster is
/// flown to.
#define SNBV_FRONTIER_KEYS(KEY, CHOICE, SECTION)                      \
  KEY(int, min_cluster_voxels, 8, .range(1, 100000).unit("voxels"),   \
      "Frontier clusters smaller than this are ignored")              \
  KEY(double, view_distance_m, 1.5, .range(0.1, 10.0).unit("m"),      \
      "A view sees a frontier cluster from at most this distance")    \
  KEY(double, max_cluster_extent_m, 1.0, .range(0.2, 20.0).unit("m"), \
      "Frontier clusters are split so that each stays within this distance of its seed voxel")

struct FrontierConfig {
  SNBV_CONFIG_MEMBERS(SNBV_FRONTIER_KEYS)
};

/// planning: the whole planner section (config/planner/<kind>.yaml at its root).
#define SNBV_PLANNING_KEYS(KEY, CHOICE, SECTION)                           \
  CHOICE(PlannerKind, kind, PlannerKind::kSnbv,                            \
         ({{"snbv", PlannerKind::kSnbv},                                   \
           {"rhnbv", PlannerKind::kRhNbv},                                 \
           {"frontier", PlannerKind::kFrontier}}),                         \
         "Planner: semantic NBV (the paper), RH-NBV or frontier baseline") \
  SECTION(BoundsConfig, bounds, {}, boundsSchema())                        \
  SECTION(RrtConfig, rrt, {}, rrtSchema())                                 \
  SECTION(GainConfig, gain, {}, gainSchema())                              \
  SECTION(YawConfig, yaw, {}, yawSchema())                                 \
  SECTION(TerminationConfig, termination, {}, terminationSchema())         \
  SECTION(LimitsConfig, limits, {}, limitsSchema())                        \
  SECTION(RhNbvConfig, rhnbv, {}, rhnbvSchema())                           \
  SECTION(FrontierConfig, frontier, {}, frontierSchema())                  \
  KEY(double, setpoint_rate_hz, 50.0, .range(5.0, 1000.0).unit("Hz"),      \
      "Rate at which the trajectory is sampled into setpoints")

struct PlanningConfig {
  SNBV_CONFIG_MEMBERS(SNBV_PLANNING_KEYS)
};

}  // namespace snbv
