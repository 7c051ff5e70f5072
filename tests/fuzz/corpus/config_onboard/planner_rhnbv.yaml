# RH-NBV, the paper's first baseline (Bircher et al. 2016, "Receding horizon next-best-view
# planner for 3D exploration"): an RRT of views grown from the current pose, the gain of a
# node Gain(n_k) = Gain(n_k-1) + Visible(n_k) exp(-lambda c(n_k)) with c the path length,
# the first edge of the best branch executed and the rest kept for the next tree. Same
# tree size, rays, free space and limits as S-NBV (a fair comparison); the semantic keys
# are unused. Loaded like config/planner/snbv.yaml.
kind: rhnbv

rrt:                        # candidate tree b_1..b_n (RRT* in observed free space)
  max_nodes: 120            # tree size per plan (each node is an evaluated viewpoint)
  max_time_s: 0.5           # anytime bound per plan: past it the best answer so far is flown
  max_edge_m: 1.0           # RRT* steering distance: the longest edge delta
  rewire_radius_m: 1.5      # RRT* neighbourhood for choosing parents and rewiring
  vehicle_radius_m: 0.3     # clearance from anything not observed FREE (unknown is not free)
  rewire: false             # RH-NBV grows a plain RRT (the planner forces it too)
  turn_candidates: 3        # views at the current position with other yaws (turning in place)
  execute_m: 0.0            # receding horizon: RH-NBV flies the first edge only (the planner forces it)
  seed: 1                   # sampler seed: same seed, same tree

gain:                       # Visible(M_o, b) and Semantic(M_l, b), eqs. 1-7
  ray_columns: 48           # rays across the 87 deg depth frustum per view (1.8 deg apart)
  ray_rows: 30              # rays across its 58 deg height
  lambda_1: 1.0             # lambda_1 [1/m]: UNKNOWN voxels weigh exp(-lambda_1 c1(d)), d = distance to L_tgt
  c_1: linear               # c1(d) = d (linear) or d^2 (quadratic)
  lambda_2: 1.0             # lambda_2 [1/m]: OCCUPIED voxels of other classes weigh exp(-lambda_2 c2(d))
  c_2: linear               # c2(d)
  eta_tgt: 5.0              # eta_tgt: weight of OCCUPIED voxels of the target class, times f(m) (eq. 6)
  n_exp: 8.0                # N_exp: rays expected through a target voxel in f(m) (eq. 6)
  lambda_o: 1.0             # lambda_o [1/m]: f_o(delta) = 1/(lambda_o delta), search (K = 1)
  lambda_l: 1.0             # lambda_l [1/m]: f_l(delta) = 1/(lambda_l delta), acquisition (K = 0)
  count_margin_m: 0.5       # UNKNOWN voxels gain only inside the flight volume grown by this [m]: Bircher et
                            # al.'s gain counts unmapped voxels inside the exploration bounding box only. < 0: all
  min_edge_m: 0.5           # delta is at least this (and at least the turn's equivalent distance): without
                            # it, 1/(lambda delta) makes hops of a few cm win and the search creeps
                            # (collapsed room, seed 1: person seen at 62 s with 0.5 m, ~190 s with 0.1 m)

termination:                # Algorithm 1: search -> acquisition -> next target
  rho: 2.0                  # "far greater": S_surround > rho (S_unknown + S_refine) ends acquisition
  c_thre: 2                 # c_thre: consecutive plans the criterion must hold (S-NBV only)
  min_label_confidence: 0.5 # label confidence a voxel needs to enter L_tgt
  max_target_extent_m: 4.0  # L_tgt stays one compact cluster within this of its seed

limits:                     # the paper's Table 1
  max_velocity_mps: 0.8
  max_acceleration_mps2: 0.8
  max_yaw_rate_radps: 0.7853981633974483   # pi/4
  tracking_margin: 0.6      # trajectories use this fraction of each limit (room for tracking error)

rhnbv:
  lambda: 0.5               # lambda [1/m]: degressive coefficient on the path length (their default)
  gain_zero: 0.0            # exploration is done when no branch gains more than this

setpoint_rate_hz: 50.0      # trajectory sampled into setpoints at this rate
