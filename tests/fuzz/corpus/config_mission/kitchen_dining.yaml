# Paper §4.1, setting 2: the person standing in a corner of the kitchen and dining room.
name: kitchen_dining
scene: kitchen_dining
targets: [person]
planner: snbv
duration_s: 300
seed: 1
noise: {depth: realsense, segmentation: clean}
onboard_config: ../sil_onboard.yaml
