# SIL scene 'small_rooms' (written by make_scenes.py; see sim_hil/README.md).
# Own: 12 x 9 x 2.6 m, six rooms of 4 x 4.5 m joined by 0.8-0.9 m doors; the way to the target refrigerator in the south-east room runs west, north, east and south through four rooms.
name: small_rooms
description: "Own: 12 x 9 x 2.6 m, six rooms of 4 x 4.5 m joined by 0.8-0.9 m doors; the way to the target refrigerator in the south-east room runs west, north, east and south through four rooms."
room: {size_m: [12, 9, 2.6], wall_thickness_m: 0.1, ceiling: true}
start: {position_m: [2, 2, 1.2], yaw_deg: 0}
objects:
  - name: wall_x4
    class: background
    instance_id: 0
    position_m: [0, 0, 0]
    parts:
      - {shape: box, position_m: [4, 0.912, 1.3], size_m: [0.12, 1.825, 2.6]}
      - {shape: box, position_m: [4, 4.487, 1.3], size_m: [0.12, 3.625, 2.6]}
      - {shape: box, position_m: [4, 8.1, 1.3], size_m: [0.12, 1.8, 2.6]}
      - {shape: box, position_m: [4, 2.25, 2.325], size_m: [0.12, 0.85, 0.55]}
      - {shape: box, position_m: [4, 6.75, 2.325], size_m: [0.12, 0.9, 0.55]}
  - name: wall_x8
    class: background
    instance_id: 0
    position_m: [0, 0, 0]
    parts:
      - {shape: box, position_m: [8, 3.175, 1.3], size_m: [0.12, 6.35, 2.6]}
      - {shape: box, position_m: [8, 8.075, 1.3], size_m: [0.12, 1.85, 2.6]}
      - {shape: box, position_m: [8, 6.75, 2.325], size_m: [0.12, 0.8, 0.55]}
  - name: wall_y45
    class: background
    instance_id: 0
    position_m: [0, 0, 0]
    parts:
      - {shape: box, position_m: [0.775, 4.5, 1.3], size_m: [1.55, 0.12, 2.6]}
      - {shape: box, position_m: [6.012, 4.5, 1.3], size_m: [7.125, 0.12, 2.6]}
      - {shape: box, position_m: [11.213, 4.5, 1.3], size_m: [1.575, 0.12, 2.6]}
      - {shape: box, position_m: [2, 4.5, 2.325], size_m: [0.9, 0.12, 0.55]}
      - {shape: box, position_m: [10, 4.5, 2.325], size_m: [0.85, 0.12, 0.55]}
  - name: couch_1
    class: couch
    instance_id: 1
    position_m: [0.6, 2.6, 0]
    parts:
      - {shape: box, position_m: [0, 0, 0.2], size_m: [0.9, 1.8, 0.3]}
      - {shape: box, position_m: [0.05, 0.4, 0.41], size_m: [0.7, 0.65, 0.12]}
      - {shape: box, position_m: [0.05, -0.4, 0.41], size_m: [0.7, 0.65, 0.12]}
      - {shape: box, position_m: [-0.35, 0, 0.6], size_m: [0.2, 1.8, 0.8]}
      - {shape: box, position_m: [0, 0.8, 0.45], size_m: [0.9, 0.2, 0.5]}
      - {shape: box, position_m: [0, -0.8, 0.45], size_m: [0.9, 0.2, 0.5]}
      - {shape: cylinder, position_m: [0.3, -0.8, 0.025], radius_m: 0.03, length_m: 0.05}
      - {shape: cylinder, position_m: [0.3, 0.8, 0.025], radius_m: 0.03, length_m: 0.05}
  - name: tv_1
    class: tv
    instance_id: 2
    position_m: [3.6, 2.6, 0]
    rpy_deg: [0, 0, 180]
    parts:
      - {shape: box, position_m: [0, 0, 0.25], size_m: [0.4, 1.4, 0.5]}
      - {shape: box, position_m: [0, 0, 0.85], size_m: [0.06, 1.2, 0.7]}
      - {shape: box, position_m: [0, 0, 0.52], size_m: [0.05, 0.08, 0.06]}
      - {shape: box, position_m: [0, 0, 0.505], size_m: [0.2, 0.35, 0.01]}
  - name: bed_1
    class: bed
    instance_id: 3
    position_m: [6, 1.2, 0]
    rpy_deg: [0, 0, 90]
    parts:
      - {shape: box, position_m: [0, 0, 0.2], size_m: [2, 1.4, 0.4]}
      - {shape: box, position_m: [0, 0, 0.5], size_m: [1.95, 1.35, 0.2]}
      - {shape: box, position_m: [-1.03, 0, 0.55], size_m: [0.06, 1.4, 1.1]}
      - {shape: box, position_m: [-0.7, 0, 0.65], size_m: [0.35, 1, 0.12]}
  - name: wardrobe_1
    class: background
    instance_id: 0
    position_m: [7.55, 3.4, 0]
    parts:
      - {shape: box, position_m: [0, 0, 1], size_m: [0.6, 1.6, 2]}
  - name: counter_nw
    class: background
    instance_id: 0
    position_m: [0.3, 6.75, 0]
    parts:
      - {shape: box, position_m: [0, -0.75, 0.92], size_m: [0.6, 0.9, 0.04]}
      - {shape: box, position_m: [0, 0.75, 0.92], size_m: [0.6, 0.9, 0.04]}
      - {shape: box, position_m: [-0.02, -0.9, 0.5], size_m: [0.56, 0.59, 0.8]}
      - {shape: box, position_m: [0.27, -0.9, 0.75], size_m: [0.02, 0.12, 0.02]}
      - {shape: box, position_m: [-0.02, -0.3, 0.5], size_m: [0.56, 0.59, 0.8]}
      - {shape: box, position_m: [0.27, -0.3, 0.75], size_m: [0.02, 0.12, 0.02]}
      - {shape: box, position_m: [-0.02, 0.3, 0.5], size_m: [0.56, 0.59, 0.8]}
      - {shape: box, position_m: [0.27, 0.3, 0.75], size_m: [0.02, 0.12, 0.02]}
      - {shape: box, position_m: [-0.02, 0.9, 0.5], size_m: [0.56, 0.59, 0.8]}
      - {shape: box, position_m: [0.27, 0.9, 0.75], size_m: [0.02, 0.12, 0.02]}
      - {shape: box, position_m: [-0.05, 0, 0.05], size_m: [0.45, 2.4, 0.1]}
  - name: sink_1
    class: sink
    instance_id: 4
    position_m: [0.3, 6.75, 0]
    parts:
      - {shape: box, position_m: [0, 0, 0.732], size_m: [0.45, 0.6, 0.025]}
      - {shape: box, position_m: [0.212, 0, 0.82], size_m: [0.025, 0.6, 0.2]}
      - {shape: box, position_m: [-0.212, 0, 0.82], size_m: [0.025, 0.6, 0.2]}
      - {shape: box, position_m: [0, 0.287, 0.82], size_m: [0.45, 0.025, 0.2]}
      - {shape: box, position_m: [0, -0.287, 0.82], size_m: [0.45, 0.025, 0.2]}
      - {shape: cylinder, position_m: [-0.275, 0, 1.07], radius_m: 0.02, length_m: 0.3}
      - {shape: capsule, position_m: [-0.185, 0, 1.22], rpy_deg: [0, 90, 0], radius_m: 0.018, length_m: 0.18}
      - {shape: cylinder, position_m: [-0.275, 0.12, 0.96], radius_m: 0.025, length_m: 0.08}
  - name: dining_table_1
    class: "dining table"
    instance_id: 5
    position_m: [2.6, 6.6, 0]
    rpy_deg: [0, 0, 90]
    parts:
      - {shape: box, position_m: [0, 0, 0.73], size_m: [1.2, 0.8, 0.04]}
      - {shape: box, position_m: [-0.54, -0.34, 0.355], size_m: [0.06, 0.06, 0.71]}
      - {shape: box, position_m: [-0.54, 0.34, 0.355], size_m: [0.06, 0.06, 0.71]}
      - {shape: box, position_m: [0.54, -0.34, 0.355], size_m: [0.06, 0.06, 0.71]}
      - {shape: box, position_m: [0.54, 0.34, 0.355], size_m: [0.06, 0.06, 0.71]}
  - name: chair_1
    class: chair
    instance_id: 6
    position_m: [2.2, 6, 0]
    rpy_deg: [0, 0, 90]
    parts:
      - {shape: box, position_m: [-0.185, -0.185, 0.23], size_m: [0.035, 0.035, 0.46]}
      - {shape: box, position_m: [-0.185, 0.185, 0.23], size_m: [0.035, 0.035, 0.46]}
      - {shape: box, position_m: [0.185, -0.185, 0.23], size_m: [0.035, 0.035, 0.46]}
      - {shape: box, position_m: [0.185, 0.185, 0.23], size_m: [0.035, 0.035, 0.46]}
      - {shape: box, position_m: [0, 0, 0.48], size_m: [0.44, 0.44, 0.04]}
      - {shape: box, position_m: [-0.185, -0.185, 0.71], size_m: [0.035, 0.035, 0.46]}
      - {shape: box, position_m: [-0.185, 0.185, 0.71], size_m: [0.035, 0.035, 0.46]}
      - {shape: box, position_m: [-0.185, 0, 0.84], size_m: [0.03, 0.44, 0.2]}
  - name: chair_2
    class: chair
    instance_id: 7
    position_m: [3, 7.2, 0]
    rpy_deg: [0, 0, -90]
    parts:
      - {shape: box, position_m: [-0.185, -0.185, 0.23], size_m: [0.035, 0.035, 0.46]}
      - {shape: box, position_m: [-0.185, 0.185, 0.23], size_m: [0.035, 0.035, 0.46]}
      - {shape: box, position_m: [0.185, -0.185, 0.23], size_m: [0.035, 0.035, 0.46]}
      - {shape: box, position_m: [0.185, 0.185, 0.23], size_m: [0.035, 0.035, 0.46]}
      - {shape: box, position_m: [0, 0, 0.48], size_m: [0.44, 0.44, 0.04]}
      - {shape: box, position_m: [-0.185, -0.185, 0.71], size_m: [0.035, 0.035, 0.46]}
      - {shape: box, position_m: [-0.185, 0.185, 0.71], size_m: [0.035, 0.035, 0.46]}
      - {shape: box, position_m: [-0.185, 0, 0.84], size_m: [0.03, 0.44, 0.2]}
  - name: shelf_1
    class: background
    instance_id: 0
    position_m: [6, 8.7, 0]
    rpy_deg: [0, 0, 90]
    parts:
      - {shape: box, position_m: [-0.18, -1.48, 1.1], size_m: [0.04, 0.04, 2.2]}
      - {shape: box, position_m: [-0.18, 1.48, 1.1], size_m: [0.04, 0.04, 2.2]}
      - {shape: box, position_m: [0.18, -1.48, 1.1], size_m: [0.04, 0.04, 2.2]}
      - {shape: box, position_m: [0.18, 1.48, 1.1], size_m: [0.04, 0.04, 2.2]}
      - {shape: box, position_m: [0, 0, 0.1], size_m: [0.4, 3, 0.03]}
      - {shape: box, position_m: [0.046, -1.21, 0.296], size_m: [0.28, 0.38, 0.361]}
      - {shape: box, position_m: [0.016, -0.691, 0.285], size_m: [0.28, 0.442, 0.341]}
      - {shape: box, position_m: [0.025, -0.27, 0.253], size_m: [0.28, 0.257, 0.277]}
      - {shape: box, position_m: [0.035, 0.147, 0.247], size_m: [0.28, 0.375, 0.263]}
      - {shape: box, position_m: [-0.044, 0.749, 0.315], size_m: [0.28, 0.35, 0.4]}
      - {shape: box, position_m: [0, 0, 0.613], size_m: [0.4, 3, 0.03]}
      - {shape: box, position_m: [0.021, -1.166, 0.743], size_m: [0.28, 0.469, 0.23]}
      - {shape: box, position_m: [0.004, -0.525, 0.749], size_m: [0.28, 0.489, 0.242]}
      - {shape: box, position_m: [-0.042, 0.151, 0.758], size_m: [0.28, 0.41, 0.262]}
      - {shape: box, position_m: [-0.036, 0.778, 0.827], size_m: [0.28, 0.369, 0.399]}
      - {shape: box, position_m: [0, 0, 1.125], size_m: [0.4, 3, 0.03]}
      - {shape: box, position_m: [-0.048, -1.173, 1.332], size_m: [0.28, 0.453, 0.384]}
      - {shape: box, position_m: [-0.015, -0.691, 1.315], size_m: [0.28, 0.263, 0.35]}
      - {shape: box, position_m: [0.037, -0.146, 1.317], size_m: [0.28, 0.344, 0.355]}
      - {shape: box, position_m: [0.003, 0.319, 1.336], size_m: [0.28, 0.389, 0.391]}
      - {shape: box, position_m: [-0.031, 0.794, 1.319], size_m: [0.28, 0.317, 0.357]}
      - {shape: box, position_m: [0, 0, 1.638], size_m: [0.4, 3, 0.03]}
      - {shape: box, position_m: [-0.037, -1.206, 1.808], size_m: [0.28, 0.389, 0.311]}
      - {shape: box, position_m: [-0.017, -0.59, 1.784], size_m: [0.28, 0.479, 0.264]}
      - {shape: box, position_m: [-0.049, 0.079, 1.78], size_m: [0.28, 0.395, 0.255]}
      - {shape: box, position_m: [-0.023, 0.645, 1.799], size_m: [0.28, 0.337, 0.293]}
      - {shape: box, position_m: [-0.042, 1.207, 1.783], size_m: [0.28, 0.432, 0.262]}
      - {shape: box, position_m: [0, 0, 2.15], size_m: [0.4, 3, 0.03]}
  - name: shelf_2
    class: background
    instance_id: 0
    position_m: [5, 5.2, 0]
    rpy_deg: [0, 0, 90]
    parts:
      - {shape: box, position_m: [-0.18, -0.78, 0.8], size_m: [0.04, 0.04, 1.6]}
      - {shape: box, position_m: [-0.18, 0.78, 0.8], size_m: [0.04, 0.04, 1.6]}
      - {shape: box, position_m: [0.18, -0.78, 0.8], size_m: [0.04, 0.04, 1.6]}
      - {shape: box, position_m: [0.18, 0.78, 0.8], size_m: [0.04, 0.04, 1.6]}
      - {shape: box, position_m: [0, 0, 0.1], size_m: [0.4, 1.6, 0.03]}
      - {shape: box, position_m: [0.006, -0.461, 0.217], size_m: [0.28, 0.478, 0.204]}
      - {shape: box, position_m: [0.046, 0.14, 0.288], size_m: [0.28, 0.351, 0.346]}
      - {shape: box, position_m: [0, 0, 0.825], size_m: [0.4, 1.6, 0.03]}
      - {shape: box, position_m: [-0.025, -0.526, 0.96], size_m: [0.28, 0.348, 0.239]}
      - {shape: box, position_m: [0.034, -0.133, 0.961], size_m: [0.28, 0.278, 0.242]}
      - {shape: box, position_m: [0.031, 0.389, 1.032], size_m: [0.28, 0.451, 0.384]}
      - {shape: box, position_m: [0, 0, 1.55], size_m: [0.4, 1.6, 0.03]}
  - name: desk_1
    class: "dining table"
    instance_id: 8
    position_m: [10.5, 8.2, 0]
    parts:
      - {shape: box, position_m: [0, 0, 0.73], size_m: [1.6, 0.8, 0.04]}
      - {shape: box, position_m: [-0.74, -0.34, 0.355], size_m: [0.06, 0.06, 0.71]}
      - {shape: box, position_m: [-0.74, 0.34, 0.355], size_m: [0.06, 0.06, 0.71]}
      - {shape: box, position_m: [0.74, -0.34, 0.355], size_m: [0.06, 0.06, 0.71]}
      - {shape: box, position_m: [0.74, 0.34, 0.355], size_m: [0.06, 0.06, 0.71]}
  - name: office_chair
    class: chair
    instance_id: 9
    position_m: [10.5, 7.5, 0]
    rpy_deg: [0, 0, 90]
    parts:
      - {shape: box, position_m: [-0.185, -0.185, 0.23], size_m: [0.035, 0.035, 0.46]}
      - {shape: box, position_m: [-0.185, 0.185, 0.23], size_m: [0.035, 0.035, 0.46]}
      - {shape: box, position_m: [0.185, -0.185, 0.23], size_m: [0.035, 0.035, 0.46]}
      - {shape: box, position_m: [0.185, 0.185, 0.23], size_m: [0.035, 0.035, 0.46]}
      - {shape: box, position_m: [0, 0, 0.48], size_m: [0.44, 0.44, 0.04]}
      - {shape: box, position_m: [-0.185, -0.185, 0.71], size_m: [0.035, 0.035, 0.46]}
      - {shape: box, position_m: [-0.185, 0.185, 0.71], size_m: [0.035, 0.035, 0.46]}
      - {shape: box, position_m: [-0.185, 0, 0.84], size_m: [0.03, 0.44, 0.2]}
  - name: potted_plant_1
    class: "potted plant"
    instance_id: 10
    position_m: [11.6, 5, 0]
    parts:
      - {shape: cylinder, position_m: [0, 0, 0.15], radius_m: 0.15, length_m: 0.3}
      - {shape: cylinder, position_m: [0, 0, 0.6], radius_m: 0.02, length_m: 0.6}
      - {shape: sphere, position_m: [0, 0, 1], radius_m: 0.28}
      - {shape: sphere, position_m: [0.12, 0.1, 0.85], radius_m: 0.18}
  - name: refrigerator_1
    class: refrigerator
    instance_id: 11
    position_m: [11.6, 0.5, 0]
    rpy_deg: [0, 0, 180]
    parts:
      - {shape: box, position_m: [0, 0, 0.945], size_m: [0.7, 0.75, 1.81]}
      - {shape: box, position_m: [0.36, 0, 1.3], size_m: [0.02, 0.73, 0.01]}
      - {shape: cylinder, position_m: [0.39, 0.295, 1.55], radius_m: 0.015, length_m: 0.35}
      - {shape: cylinder, position_m: [0.39, 0.295, 0.95], radius_m: 0.015, length_m: 0.5}
      - {shape: box, position_m: [0, 0, 0.01], size_m: [0.65, 0.7, 0.02]}
  - name: counter_se
    class: background
    instance_id: 0
    position_m: [11.7, 2.2, 0]
    rpy_deg: [0, 0, 180]
    parts:
      - {shape: box, position_m: [0, 0, 0.92], size_m: [0.6, 1.8, 0.04]}
      - {shape: box, position_m: [-0.02, -0.6, 0.5], size_m: [0.56, 0.59, 0.8]}
      - {shape: box, position_m: [0.27, -0.6, 0.75], size_m: [0.02, 0.12, 0.02]}
      - {shape: box, position_m: [-0.02, 0, 0.5], size_m: [0.56, 0.59, 0.8]}
      - {shape: box, position_m: [0.27, 0, 0.75], size_m: [0.02, 0.12, 0.02]}
      - {shape: box, position_m: [-0.02, 0.6, 0.5], size_m: [0.56, 0.59, 0.8]}
      - {shape: box, position_m: [0.27, 0.6, 0.75], size_m: [0.02, 0.12, 0.02]}
      - {shape: box, position_m: [-0.05, 0, 0.05], size_m: [0.45, 1.8, 0.1]}
  - name: table_se
    class: "dining table"
    instance_id: 12
    position_m: [9.2, 2, 0]
    parts:
      - {shape: box, position_m: [0, 0, 0.73], size_m: [1, 0.7, 0.04]}
      - {shape: box, position_m: [-0.44, -0.29, 0.355], size_m: [0.06, 0.06, 0.71]}
      - {shape: box, position_m: [-0.44, 0.29, 0.355], size_m: [0.06, 0.06, 0.71]}
      - {shape: box, position_m: [0.44, -0.29, 0.355], size_m: [0.06, 0.06, 0.71]}
      - {shape: box, position_m: [0.44, 0.29, 0.355], size_m: [0.06, 0.06, 0.71]}
# Privileged ground truth: the harness's metrics read it, the onboard side never does.
targets:
  - {class: refrigerator, instance_id: 11, position_m: [11.6, 0.5, 0.95], roi_margin_m: 0.8}
