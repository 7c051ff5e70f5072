# SIL scene 'kitchen_dining_multi' (written by make_scenes.py; see sim_hil/README.md).
# Paper 4.1: the kitchen and dining room with two targets: the refrigerator, then the sink.
name: kitchen_dining_multi
description: "Paper 4.1: the kitchen and dining room with two targets: the refrigerator, then the sink."
room: {size_m: [16, 10, 3.5], wall_thickness_m: 0.1, ceiling: true}
start: {position_m: [12, 6.5, 1.3], yaw_deg: -30}
objects:
  - name: counter_north_1
    class: background
    instance_id: 0
    position_m: [1.8, 9.7, 0]
    rpy_deg: [0, 0, -90]
    parts:
      - {shape: box, position_m: [0, -0.65, 0.92], size_m: [0.6, 1.7, 0.04]}
      - {shape: box, position_m: [0, 1.15, 0.92], size_m: [0.6, 0.7, 0.04]}
      - {shape: box, position_m: [-0.02, -1.2, 0.5], size_m: [0.56, 0.59, 0.8]}
      - {shape: box, position_m: [0.27, -1.2, 0.75], size_m: [0.02, 0.12, 0.02]}
      - {shape: box, position_m: [-0.02, -0.6, 0.5], size_m: [0.56, 0.59, 0.8]}
      - {shape: box, position_m: [0.27, -0.6, 0.75], size_m: [0.02, 0.12, 0.02]}
      # the two cabinets under the sink end below its basin (0.72 m): an apron-front sink, its
      # basin open and its front showing (they reached 0.9 m and filled the basin, leaving only
      # the 2.5 cm rim and the faucet to be seen and labelled)
      - {shape: box, position_m: [-0.02, 0, 0.4], size_m: [0.56, 0.59, 0.6]}
      - {shape: box, position_m: [0.27, 0, 0.6], size_m: [0.02, 0.12, 0.02]}
      - {shape: box, position_m: [-0.02, 0.6, 0.4], size_m: [0.56, 0.59, 0.6]}
      - {shape: box, position_m: [0.27, 0.6, 0.6], size_m: [0.02, 0.12, 0.02]}
      - {shape: box, position_m: [-0.02, 1.2, 0.5], size_m: [0.56, 0.59, 0.8]}
      - {shape: box, position_m: [0.27, 1.2, 0.75], size_m: [0.02, 0.12, 0.02]}
      - {shape: box, position_m: [-0.05, 0, 0.05], size_m: [0.45, 3, 0.1]}
  - name: sink_1
    class: sink
    instance_id: 1
    position_m: [2.3, 9.7, 0]
    rpy_deg: [0, 0, -90]
    parts:
      - {shape: box, position_m: [0, 0, 0.732], size_m: [0.45, 0.6, 0.025]}
      - {shape: box, position_m: [0.212, 0, 0.82], size_m: [0.025, 0.6, 0.2]}
      - {shape: box, position_m: [-0.212, 0, 0.82], size_m: [0.025, 0.6, 0.2]}
      - {shape: box, position_m: [0, 0.287, 0.82], size_m: [0.45, 0.025, 0.2]}
      - {shape: box, position_m: [0, -0.287, 0.82], size_m: [0.45, 0.025, 0.2]}
      - {shape: cylinder, position_m: [-0.275, 0, 1.07], radius_m: 0.02, length_m: 0.3}
      - {shape: capsule, position_m: [-0.185, 0, 1.22], rpy_deg: [0, 90, 0], radius_m: 0.018, length_m: 0.18}
      - {shape: cylinder, position_m: [-0.275, 0.12, 0.96], radius_m: 0.025, length_m: 0.08}
  - name: oven_1
    class: oven
    instance_id: 2
    position_m: [3.6, 9.7, 0]
    rpy_deg: [0, 0, -90]
    parts:
      - {shape: box, position_m: [0, 0, 0.45], size_m: [0.6, 0.6, 0.9]}
      - {shape: box, position_m: [0.31, 0, 0.5], size_m: [0.02, 0.5, 0.4]}
      - {shape: cylinder, position_m: [0.33, 0, 0.75], rpy_deg: [90, 0, 0], radius_m: 0.012, length_m: 0.45}
  - name: counter_north_2
    class: background
    instance_id: 0
    position_m: [4.65, 9.7, 0]
    rpy_deg: [0, 0, -90]
    parts:
      - {shape: box, position_m: [0, 0, 0.92], size_m: [0.6, 1.5, 0.04]}
      - {shape: box, position_m: [-0.02, -0.375, 0.5], size_m: [0.56, 0.74, 0.8]}
      - {shape: box, position_m: [0.27, -0.375, 0.75], size_m: [0.02, 0.12, 0.02]}
      - {shape: box, position_m: [-0.02, 0.375, 0.5], size_m: [0.56, 0.74, 0.8]}
      - {shape: box, position_m: [0.27, 0.375, 0.75], size_m: [0.02, 0.12, 0.02]}
      - {shape: box, position_m: [-0.05, 0, 0.05], size_m: [0.45, 1.5, 0.1]}
  - name: wall_cabinets_north
    class: background
    instance_id: 0
    position_m: [3, 9.825, 0]
    rpy_deg: [0, 0, -90]
    parts:
      - {shape: box, position_m: [0, 0, 1.85], size_m: [0.35, 4.6, 0.7]}
      - {shape: box, position_m: [0.185, -1.971, 1.6], size_m: [0.02, 0.1, 0.02]}
      - {shape: box, position_m: [0.185, -1.314, 1.6], size_m: [0.02, 0.1, 0.02]}
      - {shape: box, position_m: [0.185, -0.657, 1.6], size_m: [0.02, 0.1, 0.02]}
      - {shape: box, position_m: [0.185, 0, 1.6], size_m: [0.02, 0.1, 0.02]}
      - {shape: box, position_m: [0.185, 0.657, 1.6], size_m: [0.02, 0.1, 0.02]}
      - {shape: box, position_m: [0.185, 1.314, 1.6], size_m: [0.02, 0.1, 0.02]}
      - {shape: box, position_m: [0.185, 1.971, 1.6], size_m: [0.02, 0.1, 0.02]}
  - name: microwave_1
    class: microwave
    instance_id: 3
    position_m: [1.2, 9.75, 0.94]
    rpy_deg: [0, 0, -90]
    parts:
      - {shape: box, position_m: [0, 0, 0.15], size_m: [0.35, 0.5, 0.3]}
      - {shape: box, position_m: [0.18, -0.05, 0.15], size_m: [0.01, 0.3, 0.2]}
  - name: refrigerator_1
    class: refrigerator
    instance_id: 4
    position_m: [6, 9.6, 0]
    rpy_deg: [0, 0, -90]
    parts:
      - {shape: box, position_m: [0, 0, 0.945], size_m: [0.7, 0.75, 1.81]}
      - {shape: box, position_m: [0.36, 0, 1.3], size_m: [0.02, 0.73, 0.01]}
      - {shape: cylinder, position_m: [0.39, 0.295, 1.55], radius_m: 0.015, length_m: 0.35}
      - {shape: cylinder, position_m: [0.39, 0.295, 0.95], radius_m: 0.015, length_m: 0.5}
      - {shape: box, position_m: [0, 0, 0.01], size_m: [0.65, 0.7, 0.02]}
  - name: counter_west
    class: background
    instance_id: 0
    position_m: [0.3, 7, 0]
    parts:
      - {shape: box, position_m: [0, 0, 0.92], size_m: [0.6, 3.4, 0.04]}
      - {shape: box, position_m: [-0.02, -1.417, 0.5], size_m: [0.56, 0.557, 0.8]}
      - {shape: box, position_m: [0.27, -1.417, 0.75], size_m: [0.02, 0.12, 0.02]}
      - {shape: box, position_m: [-0.02, -0.85, 0.5], size_m: [0.56, 0.557, 0.8]}
      - {shape: box, position_m: [0.27, -0.85, 0.75], size_m: [0.02, 0.12, 0.02]}
      - {shape: box, position_m: [-0.02, -0.283, 0.5], size_m: [0.56, 0.557, 0.8]}
      - {shape: box, position_m: [0.27, -0.283, 0.75], size_m: [0.02, 0.12, 0.02]}
      - {shape: box, position_m: [-0.02, 0.283, 0.5], size_m: [0.56, 0.557, 0.8]}
      - {shape: box, position_m: [0.27, 0.283, 0.75], size_m: [0.02, 0.12, 0.02]}
      - {shape: box, position_m: [-0.02, 0.85, 0.5], size_m: [0.56, 0.557, 0.8]}
      - {shape: box, position_m: [0.27, 0.85, 0.75], size_m: [0.02, 0.12, 0.02]}
      - {shape: box, position_m: [-0.02, 1.417, 0.5], size_m: [0.56, 0.557, 0.8]}
      - {shape: box, position_m: [0.27, 1.417, 0.75], size_m: [0.02, 0.12, 0.02]}
      - {shape: box, position_m: [-0.05, 0, 0.05], size_m: [0.45, 3.4, 0.1]}
  - name: kitchen_island
    class: background
    instance_id: 0
    position_m: [3.4, 7.2, 0]
    parts:
      - {shape: box, position_m: [0, 0, 0.92], size_m: [0.9, 2, 0.04]}
      - {shape: box, position_m: [-0.02, -0.667, 0.5], size_m: [0.86, 0.657, 0.8]}
      - {shape: box, position_m: [0.42, -0.667, 0.75], size_m: [0.02, 0.12, 0.02]}
      - {shape: box, position_m: [-0.02, 0, 0.5], size_m: [0.86, 0.657, 0.8]}
      - {shape: box, position_m: [0.42, 0, 0.75], size_m: [0.02, 0.12, 0.02]}
      - {shape: box, position_m: [-0.02, 0.667, 0.5], size_m: [0.86, 0.657, 0.8]}
      - {shape: box, position_m: [0.42, 0.667, 0.75], size_m: [0.02, 0.12, 0.02]}
      - {shape: box, position_m: [-0.05, 0, 0.05], size_m: [0.75, 2, 0.1]}
      - {shape: box, position_m: [0, 0, 0.96], size_m: [1, 2.1, 0.04]}
  - name: stool_1
    class: chair
    instance_id: 5
    position_m: [4.2, 6.8, 0]
    rpy_deg: [0, 0, 180]
    parts:
      - {shape: box, position_m: [-0.145, -0.145, 0.325], size_m: [0.035, 0.035, 0.65]}
      - {shape: box, position_m: [-0.145, 0.145, 0.325], size_m: [0.035, 0.035, 0.65]}
      - {shape: box, position_m: [0.145, -0.145, 0.325], size_m: [0.035, 0.035, 0.65]}
      - {shape: box, position_m: [0.145, 0.145, 0.325], size_m: [0.035, 0.035, 0.65]}
      - {shape: box, position_m: [0, 0, 0.67], size_m: [0.36, 0.36, 0.04]}
      - {shape: box, position_m: [-0.145, -0.145, 0.9], size_m: [0.035, 0.035, 0.46]}
      - {shape: box, position_m: [-0.145, 0.145, 0.9], size_m: [0.035, 0.035, 0.46]}
      - {shape: box, position_m: [-0.145, 0, 1.03], size_m: [0.03, 0.36, 0.2]}
  - name: stool_2
    class: chair
    instance_id: 6
    position_m: [4.2, 7.6, 0]
    rpy_deg: [0, 0, 180]
    parts:
      - {shape: box, position_m: [-0.145, -0.145, 0.325], size_m: [0.035, 0.035, 0.65]}
      - {shape: box, position_m: [-0.145, 0.145, 0.325], size_m: [0.035, 0.035, 0.65]}
      - {shape: box, position_m: [0.145, -0.145, 0.325], size_m: [0.035, 0.035, 0.65]}
      - {shape: box, position_m: [0.145, 0.145, 0.325], size_m: [0.035, 0.035, 0.65]}
      - {shape: box, position_m: [0, 0, 0.67], size_m: [0.36, 0.36, 0.04]}
      - {shape: box, position_m: [-0.145, -0.145, 0.9], size_m: [0.035, 0.035, 0.46]}
      - {shape: box, position_m: [-0.145, 0.145, 0.9], size_m: [0.035, 0.035, 0.46]}
      - {shape: box, position_m: [-0.145, 0, 1.03], size_m: [0.03, 0.36, 0.2]}
  - name: dining_table_1
    class: "dining table"
    instance_id: 7
    position_m: [8.5, 5, 0]
    parts:
      - {shape: box, position_m: [0, 0, 0.73], size_m: [2, 1, 0.04]}
      - {shape: box, position_m: [-0.94, -0.44, 0.355], size_m: [0.06, 0.06, 0.71]}
      - {shape: box, position_m: [-0.94, 0.44, 0.355], size_m: [0.06, 0.06, 0.71]}
      - {shape: box, position_m: [0.94, -0.44, 0.355], size_m: [0.06, 0.06, 0.71]}
      - {shape: box, position_m: [0.94, 0.44, 0.355], size_m: [0.06, 0.06, 0.71]}
  - name: chair_1
    class: chair
    instance_id: 8
    position_m: [7.895, 4.25, 0]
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
    instance_id: 9
    position_m: [7.895, 5.75, 0]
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
  - name: chair_3
    class: chair
    instance_id: 10
    position_m: [8.5, 4.25, 0]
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
  - name: chair_4
    class: chair
    instance_id: 11
    position_m: [8.5, 5.75, 0]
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
  - name: chair_5
    class: chair
    instance_id: 12
    position_m: [9.105, 4.25, 0]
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
  - name: chair_6
    class: chair
    instance_id: 13
    position_m: [9.105, 5.75, 0]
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
  - name: potted_plant_1
    class: "potted plant"
    instance_id: 14
    position_m: [10.8, 9.4, 0]
    parts:
      - {shape: cylinder, position_m: [0, 0, 0.15], radius_m: 0.15, length_m: 0.3}
      - {shape: cylinder, position_m: [0, 0, 0.6], radius_m: 0.02, length_m: 0.6}
      - {shape: sphere, position_m: [0, 0, 1], radius_m: 0.28}
      - {shape: sphere, position_m: [0.12, 0.1, 0.85], radius_m: 0.18}
  - name: couch_1
    class: couch
    instance_id: 15
    position_m: [14.6, 3.6, 0]
    rpy_deg: [0, 0, 180]
    parts:
      - {shape: box, position_m: [0, 0, 0.2], size_m: [0.9, 2.2, 0.3]}
      - {shape: box, position_m: [0.05, 0.5, 0.41], size_m: [0.7, 0.85, 0.12]}
      - {shape: box, position_m: [0.05, -0.5, 0.41], size_m: [0.7, 0.85, 0.12]}
      - {shape: box, position_m: [-0.35, 0, 0.6], size_m: [0.2, 2.2, 0.8]}
      - {shape: box, position_m: [0, 1, 0.45], size_m: [0.9, 0.2, 0.5]}
      - {shape: box, position_m: [0, -1, 0.45], size_m: [0.9, 0.2, 0.5]}
      - {shape: cylinder, position_m: [0.3, -1, 0.025], radius_m: 0.03, length_m: 0.05}
      - {shape: cylinder, position_m: [0.3, 1, 0.025], radius_m: 0.03, length_m: 0.05}
  - name: couch_2
    class: couch
    instance_id: 16
    position_m: [12.6, 1.2, 0]
    rpy_deg: [0, 0, 90]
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
    instance_id: 17
    position_m: [10.7, 3.6, 0]
    parts:
      - {shape: box, position_m: [0, 0, 0.25], size_m: [0.4, 1.4, 0.5]}
      - {shape: box, position_m: [0, 0, 0.85], size_m: [0.06, 1.2, 0.7]}
      - {shape: box, position_m: [0, 0, 0.52], size_m: [0.05, 0.08, 0.06]}
      - {shape: box, position_m: [0, 0, 0.505], size_m: [0.2, 0.35, 0.01]}
  - name: coffee_table
    class: background
    instance_id: 0
    position_m: [12.9, 3.6, 0]
    parts:
      - {shape: box, position_m: [0, 0, 0.43], size_m: [1, 0.6, 0.04]}
      - {shape: box, position_m: [-0.44, -0.24, 0.205], size_m: [0.06, 0.06, 0.41]}
      - {shape: box, position_m: [-0.44, 0.24, 0.205], size_m: [0.06, 0.06, 0.41]}
      - {shape: box, position_m: [0.44, -0.24, 0.205], size_m: [0.06, 0.06, 0.41]}
      - {shape: box, position_m: [0.44, 0.24, 0.205], size_m: [0.06, 0.06, 0.41]}
  - name: shelf_1
    class: background
    instance_id: 0
    position_m: [15.7, 7, 0]
    rpy_deg: [0, 0, 180]
    parts:
      - {shape: box, position_m: [-0.18, -0.78, 1.1], size_m: [0.04, 0.04, 2.2]}
      - {shape: box, position_m: [-0.18, 0.78, 1.1], size_m: [0.04, 0.04, 2.2]}
      - {shape: box, position_m: [0.18, -0.78, 1.1], size_m: [0.04, 0.04, 2.2]}
      - {shape: box, position_m: [0.18, 0.78, 1.1], size_m: [0.04, 0.04, 2.2]}
      - {shape: box, position_m: [0, 0, 0.1], size_m: [0.4, 1.6, 0.03]}
      - {shape: box, position_m: [-0.013, -0.545, 0.269], size_m: [0.28, 0.309, 0.309]}
      - {shape: box, position_m: [-0.049, -0.017, 0.222], size_m: [0.28, 0.406, 0.213]}
      - {shape: box, position_m: [0, 0, 0.613], size_m: [0.4, 1.6, 0.03]}
      - {shape: box, position_m: [0.05, -0.543, 0.751], size_m: [0.28, 0.315, 0.247]}
      - {shape: box, position_m: [0.014, -0.012, 0.775], size_m: [0.28, 0.459, 0.295]}
      - {shape: box, position_m: [0.002, 0.502, 0.814], size_m: [0.28, 0.409, 0.374]}
      - {shape: box, position_m: [0, 0, 1.125], size_m: [0.4, 1.6, 0.03]}
      - {shape: box, position_m: [0.026, -0.491, 1.246], size_m: [0.28, 0.418, 0.213]}
      - {shape: box, position_m: [0.037, 0.049, 1.243], size_m: [0.28, 0.325, 0.206]}
      - {shape: box, position_m: [0.021, 0.571, 1.328], size_m: [0.28, 0.43, 0.376]}
      - {shape: box, position_m: [0, 0, 1.638], size_m: [0.4, 1.6, 0.03]}
      - {shape: box, position_m: [-0.006, -0.526, 1.833], size_m: [0.28, 0.349, 0.36]}
      - {shape: box, position_m: [-0.036, 0.121, 1.762], size_m: [0.28, 0.47, 0.219]}
      - {shape: box, position_m: [0, 0, 2.15], size_m: [0.4, 1.6, 0.03]}
  - name: person_1
    class: person
    instance_id: 18
    position_m: [15.35, 9.35, 0]
    rpy_deg: [0, 0, -135]
    parts:
      - {shape: capsule, position_m: [0, 0.103, 0.473], radius_m: 0.072, length_m: 0.802}
      - {shape: capsule, position_m: [0, -0.103, 0.473], radius_m: 0.072, length_m: 0.802}
      - {shape: box, position_m: [0, 0, 0.957], size_m: [0.226, 0.37, 0.165]}
      - {shape: capsule, position_m: [0, 0, 1.255], radius_m: 0.165, length_m: 0.309}
      - {shape: capsule, position_m: [0, 0, 1.471], rpy_deg: [90, 0, 0], radius_m: 0.072, length_m: 0.309}
      - {shape: cylinder, position_m: [0, 0, 1.605], radius_m: 0.051, length_m: 0.103}
      - {shape: sphere, position_m: [0.01, 0, 1.707], radius_m: 0.113}
      - {shape: sphere, position_m: [0.093, 0, 1.687], radius_m: 0.026}
      - {shape: capsule, position_m: [0, 0.257, 1.152], rpy_deg: [-6, 0, 0], radius_m: 0.051, length_m: 0.566}
      - {shape: capsule, position_m: [0, -0.257, 1.152], rpy_deg: [6, 0, 0], radius_m: 0.051, length_m: 0.566}
# Privileged ground truth: the harness's metrics read it, the onboard side never does.
targets:
  - {class: refrigerator, instance_id: 4, position_m: [6, 9.6, 0.95], roi_margin_m: 0.8}
  - {class: sink, instance_id: 1, position_m: [2.3, 9.7, 0.8], roi_margin_m: 0.8}
