# Paper §4.1, setting 1: find and acquire the standing person in the collapsed room.
name: collapsed_room
scene: collapsed_room
targets: [person]
planner: snbv
duration_s: 300
seed: 1
noise: {depth: realsense, segmentation: clean}
onboard_config: ../sil_onboard.yaml
