# Own scene (issue 19, search on scenes not tuned on): a person lying in an office off a 22 m corridor, doors 0.8-0.9 m.
name: corridor_offices
scene: corridor_offices
targets: [person]
planner: snbv
duration_s: 400
seed: 1
noise: {depth: realsense, segmentation: clean}
onboard_config: ../sil_onboard.yaml
