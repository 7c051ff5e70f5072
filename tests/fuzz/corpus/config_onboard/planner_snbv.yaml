# The semantic-aware next-best-view planner of the paper (S-NBV, §3.3, eqs. 1-7,
# Algorithm 1). Every planner constant is here, named after the paper's symbols. Loaded
# before the onboard file (config/onboard.yaml, config/sil_onboard.yaml), whose optional
# `planning:` keys override these for one vehicle. The flight volume (`bounds`) comes
# with the mission; the frustums (depth 87 x 58 deg, RGB 68 x 42 deg, 5 m) are the
# camera's, in the onboard file's perception.camera section.
kind: snbv

rrt:                        # candidate tree b_1..b_n (RRT* in observed free space)
  max_nodes: 120            # tree size per plan (each node is an evaluated viewpoint)
  max_time_s: 0.5           # anytime bound per plan: past it the best answer so far is flown
  max_edge_m: 1.0           # RRT* steering distance: the longest edge delta
  rewire_radius_m: 1.5      # RRT* neighbourhood for choosing parents and rewiring
  vehicle_radius_m: 0.3     # clearance from anything not observed FREE (unknown is not free)
  rewire: true              # RRT* (true); RH-NBV's plain RRT is false
  turn_candidates: 3        # views at the current position with other yaws (turning in place)
  execute_m: 0.0            # receding horizon: fly the best branch b_1, b_2, .. until this much path [m] (b_1 at
                            # least), keep the rest as the next tree's seed; 0 = b_1 only
  execute_search_m: 3.0     # the same in search plans (K = 1); < 0: execute_m. 3 m: the target found at
                            # 34 / 78 / 8 s mean against 40 / 128 / 9 s with b_1 only, fewer search views
                            # (3 settings x 3 seeds, docs/heading_choice.md)
  seed: 1                   # sampler seed: same seed, same tree

gain:                       # Visible(M_o, b) and Semantic(M_l, b), eqs. 1-7
  ray_columns: 48           # rays across the 87 deg depth frustum per view (1.8 deg apart)
  ray_rows: 30              # rays across its 58 deg height
  lambda_1: 3.0             # lambda_1 [1/m]: UNKNOWN voxels weigh exp(-lambda_1 c1(d)), d = distance to L_tgt.
                            # With a heading per view, 1.0 let unknown space metres from the target draw
                            # the views away (directivity from detection 0.79 / 0.68 / 0.75); 3.0: 0.90 /
                            # 0.91 / 0.92; 5.0: 0.88 / 0.98 / 0.90 (docs/heading_choice.md)
  c_1: linear               # c1(d) = d (linear) or d^2 (quadratic)
  lambda_2: 1.0             # lambda_2 [1/m]: OCCUPIED voxels of other classes weigh exp(-lambda_2 c2(d))
  c_2: linear               # c2(d)
  eta_tgt: 5.0              # eta_tgt: weight of OCCUPIED voxels of the target class, times f(m) (eq. 6)
  n_exp: 8.0                # N_exp: rays expected through a target voxel in f(m) (eq. 6)
  lambda_o: 1.0             # lambda_o [1/m]: f_o(delta) = 1/(lambda_o delta), search (K = 1)
  lambda_l: 1.0             # lambda_l [1/m]: f_l(delta) = 1/(lambda_l delta), acquisition (K = 0)
  count_margin_m: 0.5       # UNKNOWN voxels gain (Visible, S_unknown) only inside the flight volume grown by
                            # this [m] (0.5: the room; unknown below the floor, above the ceiling, behind
                            # walls is never seen); < 0: every voxel of M_o the rays cross (the paper's eq. 2).
                            # With a heading per view, -1 turned search views to the walls: the kitchen's
                            # person was missed in 1 of 3 runs and found at 192 s mean; 0.5: found in every
                            # run (docs/heading_choice.md)
  s_unknown_margin_m: 0.5   # the same for S_unknown, i.e. in acquisition plans (K = 0); < 0: as count_margin_m.
                            # Unknown space behind the walls next to a target is never seen, yet rays reach it
                            # through unknown space: counted, it kept S_unknown at 200-1300 against S_surround
                            # 1-15 for all 400 s of the two-target kitchen, and acquisition never ended
  min_edge_m: 0.5           # delta is at least this (and at least the turn's equivalent distance): without
                            # it, 1/(lambda delta) makes hops of a few cm win and the search creeps
                            # (collapsed room, seed 1: person seen at 62 s with 0.5 m, ~190 s with 0.1 m)

yaw:                        # the heading of each candidate view
  choose: true              # each node takes the heading of largest own gain (Visible in search, Semantic in
                            # acquisition) reachable on its edge within the yaw-rate limit; false: random yaw
  step_deg: 5.0             # heading step = column spacing of the ray panorama the choice is made on
  rows: 10                  # panorama rows across the depth frustum's 58 deg height
  near_best: 0.05           # headings within 5 % of the best gain form a plateau; its middle is flown (a
                            # target wholly in view over 50 deg of headings is centred, not left at the edge)

termination:                # Algorithm 1: search -> acquisition -> next target
  rho: 1.5                  # "far greater": S_surround > rho (S_unknown + S_refine) ends acquisition.
                            # With a heading per view (lambda_1 3, search horizon 3 m): rho 1.5 against 2
                            # gave directivity from detection 0.93 / 0.97 / 0.83 against 0.91 / 0.97 / 0.86
                            # and the same surface coverage (docs/heading_choice.md)
  c_thre: 2                 # c_thre: consecutive plans the criterion must hold (plans in which L_tgt grew
                            # are not tested). Two-target kitchen, seed 1: rho 10 / c_thre 3 ended the
                            # refrigerator at 350 s, rho 3 / 3 at 340 s, rho 2 / 3 at 293 s, rho 2 / 2 at
                            # 157 s; its ROI progress levels off about 60 s after acquisition starts
  min_label_confidence: 0.5 # label confidence a voxel needs to enter L_tgt
  max_target_extent_m: 4.0  # L_tgt stays one compact cluster within this of its seed

limits:                     # the paper's Table 1
  max_velocity_mps: 0.8
  max_acceleration_mps2: 0.8
  max_yaw_rate_radps: 0.7853981633974483   # pi/4
  tracking_margin: 0.6      # trajectories use this fraction of each limit (room for tracking error)

setpoint_rate_hz: 50.0      # trajectory sampled into setpoints at this rate
