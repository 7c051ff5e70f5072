#include "snbv/planning/config_schema.hpp"

namespace snbv {

namespace {

const config::TypedSection<RrtConfig>& rrtSchema() {
  static const auto schema = [] {
    config::TypedSection<RrtConfig> s("rrt", "RRT* candidate tree in observed free space");
    s.add("max_nodes", &RrtConfig::max_nodes).range(2, 100000).unit("nodes").doc("Tree size bound per plan");
    s.add("max_time_s", &RrtConfig::max_time_s).range(0.001, 30.0).unit("s").doc("Time bound per plan");
    s.add("max_edge_m", &RrtConfig::max_edge_m).range(0.05, 10.0).unit("m").doc("RRT* steering distance");
    s.add("rewire_radius_m", &RrtConfig::rewire_radius_m)
        .range(0.05, 20.0)
        .unit("m")
        .doc("RRT* rewiring radius");
    s.add("vehicle_radius_m", &RrtConfig::vehicle_radius_m)
        .range(0.05, 2.0)
        .unit("m")
        .doc("Clearance kept from anything not observed free");
    s.add("rewire", &RrtConfig::rewire).doc("RRT* rewiring (true) or a plain RRT as in RH-NBV (false)");
    s.add("turn_candidates", &RrtConfig::turn_candidates)
        .range(0, 16)
        .unit("views")
        .doc("Candidate views at the current position with evenly spaced other yaws (turning in place)");
    s.add("execute_m", &RrtConfig::execute_m)
        .range(0.0, 100.0)
        .unit("m")
        .doc(
            "Receding horizon: fly the best branch node by node until this much path (at least b_1); "
            "0 = first edge only (RH-NBV)");
    s.add("execute_search_m", &RrtConfig::execute_search_m)
        .range(-1.0, 100.0)
        .unit("m")
        .doc("As execute_m, for S-NBV's search plans (K = 1); < 0: execute_m");
    s.add("straighten_m", &RrtConfig::straighten_m)
        .range(0.0, 10.0)
        .unit("m")
        .doc(
            "A flown branch's nodes are joined by one straight segment (no stop at the nodes between) when "
            "it "
            "keeps the clearance and passes within this of every node it drops; 0 = stop at every node");
    s.add("seed", &RrtConfig::seed).range(0, 4294967295.0).doc("Sampler seed: same seed, same tree");
    return s;
  }();
  return schema;
}

const config::TypedSection<BoundsConfig>& boundsSchema() {
  static const auto schema = [] {
    config::TypedSection<BoundsConfig> s("bounds", "Flight volume the planner may use (W, ENU)");
    s.add("min_m", &BoundsConfig::min_m).range(-1000.0, 1000.0).unit("m").doc("Lower corner [x, y, z]");
    s.add("max_m", &BoundsConfig::max_m).range(-1000.0, 1000.0).unit("m").doc("Upper corner [x, y, z]");
    s.addCheck("max_m", "max_m above min_m on every axis", [](const BoundsConfig& b) {
      for (int i = 0; i < 3; ++i) {
        if (!(b.max_m[static_cast<std::size_t>(i)] > b.min_m[static_cast<std::size_t>(i)]))
          return std::string("empty flight volume");
      }
      return std::string();
    });
    return s;
  }();
  return schema;
}

const config::TypedSection<GainConfig>& gainSchema() {
  static const auto schema = [] {
    config::TypedSection<GainConfig> s("gain", "Visibility and semantic gains (paper eqs. 1-7)");
    s.add("lambda_1", &GainConfig::lambda_1)
        .range(0.0, 100.0)
        .unit("1/m")
        .doc("lambda_1 in exp(-lambda_1 c1(d)) for UNKNOWN voxels");
    s.add("lambda_2", &GainConfig::lambda_2)
        .range(0.0, 100.0)
        .unit("1/m")
        .doc("lambda_2 in exp(-lambda_2 c2(d)) for non-target OCCUPIED voxels");
    s.addChoice("c_1", &GainConfig::c_1,
                {{"linear", DiscountCost::kLinear}, {"quadratic", DiscountCost::kQuadratic}})
        .doc("c1(d) of eq. 5: d or d^2");
    s.addChoice("c_2", &GainConfig::c_2,
                {{"linear", DiscountCost::kLinear}, {"quadratic", DiscountCost::kQuadratic}})
        .doc("c2(d) of eq. 5: d or d^2");
    s.add("eta_tgt", &GainConfig::eta_tgt)
        .range(0.0, 1000.0)
        .doc("eta_tgt: weight of OCCUPIED target-class voxels");
    s.add("n_exp", &GainConfig::n_exp)
        .range(0.0, 10000.0)
        .unit("rays")
        .doc("N_exp: expected rays through a voxel (eq. 6)");
    s.add("lambda_o", &GainConfig::lambda_o)
        .range(0.001, 1000.0)
        .unit("1/m")
        .doc("lambda_o in f_o(delta) = 1/(lambda_o delta)");
    s.add("lambda_l", &GainConfig::lambda_l)
        .range(0.001, 1000.0)
        .unit("1/m")
        .doc("lambda_l in f_l(delta) = 1/(lambda_l delta)");
    s.add("ray_columns", &GainConfig::ray_columns)
        .range(2, 2000)
        .unit("rays")
        .doc("Rays cast across the depth frustum's width from each candidate view");
    s.add("ray_rows", &GainConfig::ray_rows)
        .range(2, 2000)
        .unit("rays")
        .doc("Rays cast across the depth frustum's height from each candidate view");
    s.add("min_edge_m", &GainConfig::min_edge_m)
        .range(0.001, 10.0)
        .unit("m")
        .doc("delta is clamped to at least this");
    s.add("count_margin_m", &GainConfig::count_margin_m)
        .range(-1.0, 100.0)
        .unit("m")
        .doc(
            "UNKNOWN voxels gain only within the flight volume grown by this (the explored space V); < 0: "
            "everywhere");
    s.add("s_unknown_margin_m", &GainConfig::s_unknown_margin_m)
        .range(-1.0, 100.0)
        .unit("m")
        .doc("As count_margin_m, for S_unknown (acquisition plans, K = 0); < 0: count_margin_m applies");
    return s;
  }();
  return schema;
}

const config::TypedSection<YawConfig>& yawSchema() {
  static const auto schema = [] {
    config::TypedSection<YawConfig> s("yaw", "Heading of each candidate view");
    s.add("choose", &YawConfig::choose)
        .doc(
            "Each view takes the heading of largest own gain (Visible in search, Semantic in acquisition) "
            "reachable on its edge within the yaw-rate limit; false: the sampled random yaw");
    s.add("step_deg", &YawConfig::step_deg)
        .range(0.25, 45.0)
        .unit("deg")
        .doc("Heading step of the choice and column spacing of the ray panorama it is made on");
    s.add("rows", &YawConfig::rows)
        .range(2, 2000)
        .unit("rays")
        .doc("Ray rows of the panorama across the depth frustum's height");
    s.add("near_best", &YawConfig::near_best)
        .range(0.0, 0.5)
        .doc(
            "Headings within this fraction of the best gain form a plateau; its middle is taken (centres the "
            "gain in the image)");
    s.add("face_target", &YawConfig::face_target)
        .doc(
            "In acquisition, the plateau's heading nearest the bearing to the target's centroid is taken, "
            "not its middle");
    return s;
  }();
  return schema;
}

const config::TypedSection<TerminationConfig>& terminationSchema() {
  static const auto schema = [] {
    config::TypedSection<TerminationConfig> s("termination", "Acquisition termination (Algorithm 1)");
    s.add("rho", &TerminationConfig::rho)
        .range(1.0, 1e6)
        .doc("'Far greater': S_surround > rho (S_unknown + S_refine)");
    s.add("c_thre", &TerminationConfig::c_thre)
        .range(1, 1000)
        .unit("plans")
        .doc("c_thre: consecutive plans the criterion must hold");
    s.add("min_label_confidence", &TerminationConfig::min_label_confidence)
        .range(0.0, 1.0)
        .doc("Label confidence a voxel needs to enter L_tgt");
    s.add("max_target_extent_m", &TerminationConfig::max_target_extent_m)
        .range(0.1, 50.0)
        .unit("m")
        .doc("L_tgt is kept one compact cluster: no voxel farther than this from its first voxel");
    return s;
  }();
  return schema;
}

const config::TypedSection<LimitsConfig>& limitsSchema() {
  static const auto schema = [] {
    config::TypedSection<LimitsConfig> s("limits", "Vehicle limits (paper, Table 1)");
    s.add("max_velocity_mps", &LimitsConfig::max_velocity_mps)
        .range(0.05, 10.0)
        .unit("m/s")
        .doc("Speed limit");
    s.add("max_acceleration_mps2", &LimitsConfig::max_acceleration_mps2)
        .range(0.05, 20.0)
        .unit("m/s^2")
        .doc("Acceleration limit");
    s.add("max_yaw_rate_radps", &LimitsConfig::max_yaw_rate_radps)
        .range(0.01, 6.3)
        .unit("rad/s")
        .doc("Yaw-rate limit");
    s.add("tracking_margin", &LimitsConfig::tracking_margin)
        .range(0.3, 1.0)
        .doc(
            "Trajectories are planned at this fraction of each limit so that the flown vehicle, with its "
            "tracking error, stays within the limits");
    return s;
  }();
  return schema;
}

const config::TypedSection<RhNbvConfig>& rhnbvSchema() {
  static const auto schema = [] {
    config::TypedSection<RhNbvConfig> s("rhnbv", "RH-NBV baseline (Bircher et al. 2016)");
    s.add("lambda", &RhNbvConfig::lambda)
        .range(0.0, 100.0)
        .unit("1/m")
        .doc("lambda in Gain(n_k) = Gain(n_k-1) + Visible exp(-lambda c(n_k)), c the path length");
    s.add("gain_zero", &RhNbvConfig::gain_zero)
        .range(0.0, 1e9)
        .doc("Exploration ends when no branch gains more");
    return s;
  }();
  return schema;
}

const config::TypedSection<FrontierConfig>& frontierSchema() {
  static const auto schema = [] {
    config::TypedSection<FrontierConfig> s("frontier", "Frontier baseline (Yoder & Scherer 2016)");
    s.add("min_cluster_voxels", &FrontierConfig::min_cluster_voxels)
        .range(1, 100000)
        .unit("voxels")
        .doc("Frontier clusters smaller than this are ignored");
    s.add("view_distance_m", &FrontierConfig::view_distance_m)
        .range(0.1, 10.0)
        .unit("m")
        .doc("A view sees a frontier cluster from at most this distance");
    s.add("max_cluster_extent_m", &FrontierConfig::max_cluster_extent_m)
        .range(0.2, 20.0)
        .unit("m")
        .doc("Frontier clusters are split so that each stays within this distance of its seed voxel");
    return s;
  }();
  return schema;
}

}  // namespace

const config::TypedSection<PlanningConfig>& planningSchema() {
  static const auto schema = [] {
    config::TypedSection<PlanningConfig> s("planning", "Semantic-aware NBV planner");
    s.addChoice(
         "kind", &PlanningConfig::kind,
         {{"snbv", PlannerKind::kSnbv}, {"rhnbv", PlannerKind::kRhNbv}, {"frontier", PlannerKind::kFrontier}})
        .doc("Planner: semantic NBV (the paper), RH-NBV or frontier baseline");
    s.addSection("bounds", &PlanningConfig::bounds, boundsSchema());
    s.addSection("rrt", &PlanningConfig::rrt, rrtSchema());
    s.addSection("gain", &PlanningConfig::gain, gainSchema());
    s.addSection("yaw", &PlanningConfig::yaw, yawSchema());
    s.addSection("termination", &PlanningConfig::termination, terminationSchema());
    s.addSection("limits", &PlanningConfig::limits, limitsSchema());
    s.addSection("rhnbv", &PlanningConfig::rhnbv, rhnbvSchema());
    s.addSection("frontier", &PlanningConfig::frontier, frontierSchema());
    s.add("setpoint_rate_hz", &PlanningConfig::setpoint_rate_hz)
        .range(5.0, 1000.0)
        .unit("Hz")
        .doc("Rate at which the trajectory is sampled into setpoints");
    return s;
  }();
  return schema;
}

}  // namespace snbv
