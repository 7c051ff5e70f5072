# The semantic-aware next-best-view planner of the paper (S-NBV, §3.3, eqs. 1-7,
# Algorithm 1). Every planner constant has its default in code, named after the paper's
# symbols (`snbv_onboard --describe-config` lists each with its meaning, unit and range);
# this file holds only the values S-NBV flies differently, each marked `# override:` with
# its reason and the sweep that chose it (README.md "Configuration"; a test checks it).
# Loaded before the onboard file (config/onboard.yaml, config/sil_onboard.yaml), whose
# optional `planning:` keys override these for one vehicle. The flight volume (`bounds`)
# comes with the mission; the frustums are the camera's (perception.camera).
kind: snbv

rrt:
  # Path flown per search plan (K = 1); the default (< 0) flies execute_m, i.e. b_1 only.
  execute_search_m: 3.0     # override: fewer search views, targets found no later (docs/heading_choice.md "Mission constants", c_l3_cm05_es30)

gain:
  # lambda_1 [1/m]: UNKNOWN voxels weigh exp(-lambda_1 c1(d)), d = distance to L_tgt.
  lambda_1: 3.0             # override: with a heading per view, 1.0 let unknown space metres from the target draw views away (docs/heading_choice.md "Mission constants", b_l1_3)
  # S_unknown counts unknown voxels within the flight volume grown by this [m]; the
  # default (< 0) takes count_margin_m (0.5), which this states for acquisition on its own.
  s_unknown_margin_m: 0.5   # override: unknown space behind walls kept acquisition from ending (docs/planner_constants.md)

termination:
  # "far greater": acquisition ends when S_surround > rho (S_unknown + S_refine).
  rho: 1.5                  # override: higher directivity from detection in two settings of three, same ROI coverage (docs/heading_choice.md "Mission constants", d_rho15)
