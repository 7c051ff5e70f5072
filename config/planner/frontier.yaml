# The frontier planner, the paper's second baseline (Yoder & Scherer 2016, "Autonomous
# exploration for infrastructure modeling with a micro aerial vehicle"): frontier voxels
# (observed FREE next to UNKNOWN) clustered; the vehicle flies the tree's path to the
# nearest view of a large-enough cluster and looks at it. Same tree, free space and limits
# as S-NBV (the defaults in code); gains and rays are unused. Holds only overrides, as
# config/planner/snbv.yaml: every constant, frontier.* included, is the code default.
kind: frontier
