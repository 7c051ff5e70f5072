# Paper §4.1, setting 3: the same kitchen, targets the refrigerator and then the sink.
name: kitchen_dining_multi
scene: kitchen_dining_multi
targets: [refrigerator, sink]
planner: snbv
duration_s: 400
seed: 1
noise: {depth: realsense, segmentation: clean}
onboard_config: ../sil_onboard.yaml
