# RH-NBV, the paper's first baseline (Bircher et al. 2016, "Receding horizon next-best-view
# planner for 3D exploration"): an RRT of views grown from the current pose, the gain of a
# node Gain(n_k) = Gain(n_k-1) + Visible(n_k) exp(-lambda c(n_k)) with c the path length,
# the first edge of the best branch executed and the rest kept for the next tree. Same
# tree size, rays, free space and limits as S-NBV (the defaults in code: a fair
# comparison); the semantic keys are unused. Holds only overrides, as
# config/planner/snbv.yaml; rhnbv.lambda (0.5, their default) and the first edge only
# (rrt.execute_m 0, forced by the planner) are the code defaults, and so is
# gain.count_margin_m (0.5 m): their gain counts unmapped voxels inside the exploration
# bounding box only.
kind: rhnbv

rrt:
  rewire: false             # override: RH-NBV grows a plain RRT (the planner forces it too; stated so the printed config says it)
