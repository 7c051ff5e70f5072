# The frontier planner, the paper's second baseline (Yoder & Scherer 2016, "Autonomous
# exploration for infrastructure modeling with a micro aerial vehicle"): frontier voxels
# (observed FREE next to UNKNOWN) clustered; the vehicle flies the tree's path to the
# nearest view of a large-enough cluster and looks at it. Same tree, free space and limits
# as S-NBV; gains and rays are unused. Loaded like config/planner/snbv.yaml.
kind: frontier

rrt:                        # candidate tree b_1..b_n (RRT* in observed free space)
  max_nodes: 120            # tree size per plan (each node is an evaluated viewpoint)
  max_time_s: 0.5           # anytime bound per plan: past it the best answer so far is flown
  max_edge_m: 1.0           # RRT* steering distance: the longest edge delta
  rewire_radius_m: 1.5      # RRT* neighbourhood for choosing parents and rewiring
  vehicle_radius_m: 0.3     # clearance from anything not observed FREE (unknown is not free)
  rewire: true              # RRT* (true); RH-NBV's plain RRT is false
  turn_candidates: 3        # views at the current position with other yaws (turning in place)
  execute_m: 0.0            # unused: the frontier planner flies the whole path to its chosen view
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

frontier:
  min_cluster_voxels: 8     # smaller frontier clusters are noise
  view_distance_m: 1.5      # a view sees a cluster from at most this far
  max_cluster_extent_m: 1.0 # clusters are split to stay this close to their seed (compact view targets)

setpoint_rate_hz: 50.0      # trajectory sampled into setpoints at this rate
