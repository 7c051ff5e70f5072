# Own scene (issue 19, search on scenes not tuned on): a refrigerator four rooms away through 0.8-0.9 m doors.
name: small_rooms
scene: small_rooms
targets: [refrigerator]
planner: snbv
duration_s: 400
seed: 1
noise: {depth: realsense, segmentation: clean}
onboard_config: ../sil_onboard.yaml
