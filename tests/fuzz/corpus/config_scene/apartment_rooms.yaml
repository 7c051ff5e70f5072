# SIL scene 'apartment_rooms' (written by make_scenes.py; see sim_hil/README.md).
# Own, harder: 14 x 12 x 2.7 m apartment, four rooms behind doorways; targets: the bathroom sink (a second sink in the kitchenette, a toilet beside it), then the person in the bedroom.
name: apartment_rooms
description: "Own, harder: 14 x 12 x 2.7 m apartment, four rooms behind doorways; targets: the bathroom sink (a second sink in the kitchenette, a toilet beside it), then the person in the bedroom."
room: {size_m: [14, 12, 2.7], wall_thickness_m: 0.1, ceiling: true}
start: {position_m: [2, 2, 1.2], yaw_deg: 90}
objects:
  - name: wall_inner_ns
    class: background
    instance_id: 0
    position_m: [0, 0, 0]
    parts:
      - {shape: box, position_m: [7, 1.25, 1.35], size_m: [0.12, 2.5, 2.7]}
      - {shape: box, position_m: [7, 6, 1.35], size_m: [0.12, 5, 2.7]}
      - {shape: box, position_m: [7, 10.75, 1.35], size_m: [0.12, 2.5, 2.7]}
      - {shape: box, position_m: [7, 3, 2.375], size_m: [0.12, 1, 0.65]}
      - {shape: box, position_m: [7, 9, 2.375], size_m: [0.12, 1, 0.65]}
  - name: wall_inner_ew_w
    class: background
    instance_id: 0
    position_m: [0, 0, 0]
    parts:
      - {shape: box, position_m: [2.25, 6, 1.35], size_m: [4.5, 0.12, 2.7]}
      - {shape: box, position_m: [6.25, 6, 1.35], size_m: [1.5, 0.12, 2.7]}
      - {shape: box, position_m: [5, 6, 2.375], size_m: [1, 0.12, 0.65]}
  - name: wall_inner_ew_e
    class: background
    instance_id: 0
    position_m: [0, 0, 0]
    parts:
      - {shape: box, position_m: [8.025, 7.5, 1.35], size_m: [2.05, 0.12, 2.7]}
      - {shape: box, position_m: [11.975, 7.5, 1.35], size_m: [4.05, 0.12, 2.7]}
      - {shape: box, position_m: [9.5, 7.5, 2.375], size_m: [0.9, 0.12, 0.65]}
  - name: counter_kitchenette
    class: background
    instance_id: 0
    position_m: [0.3, 3.5, 0]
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
    instance_id: 1
    position_m: [0.3, 3.5, 0]
    parts:
      - {shape: box, position_m: [0, 0, 0.732], size_m: [0.45, 0.6, 0.025]}
      - {shape: box, position_m: [0.212, 0, 0.82], size_m: [0.025, 0.6, 0.2]}
      - {shape: box, position_m: [-0.212, 0, 0.82], size_m: [0.025, 0.6, 0.2]}
      - {shape: box, position_m: [0, 0.287, 0.82], size_m: [0.45, 0.025, 0.2]}
      - {shape: box, position_m: [0, -0.287, 0.82], size_m: [0.45, 0.025, 0.2]}
      - {shape: cylinder, position_m: [-0.275, 0, 1.07], radius_m: 0.02, length_m: 0.3}
      - {shape: capsule, position_m: [-0.185, 0, 1.22], rpy_deg: [0, 90, 0], radius_m: 0.018, length_m: 0.18}
      - {shape: cylinder, position_m: [-0.275, 0.12, 0.96], radius_m: 0.025, length_m: 0.08}
  - name: refrigerator_1
    class: refrigerator
    instance_id: 2
    position_m: [0.45, 1, 0]
    parts:
      - {shape: box, position_m: [0, 0, 0.945], size_m: [0.7, 0.75, 1.81]}
      - {shape: box, position_m: [0.36, 0, 1.3], size_m: [0.02, 0.73, 0.01]}
      - {shape: cylinder, position_m: [0.39, 0.295, 1.55], radius_m: 0.015, length_m: 0.35}
      - {shape: cylinder, position_m: [0.39, 0.295, 0.95], radius_m: 0.015, length_m: 0.5}
      - {shape: box, position_m: [0, 0, 0.01], size_m: [0.65, 0.7, 0.02]}
  - name: couch_1
    class: couch
    instance_id: 3
    position_m: [4.5, 5.2, 0]
    rpy_deg: [0, 0, -90]
    parts:
      - {shape: box, position_m: [0, 0, 0.2], size_m: [0.9, 2, 0.3]}
      - {shape: box, position_m: [0.05, 0.45, 0.41], size_m: [0.7, 0.75, 0.12]}
      - {shape: box, position_m: [0.05, -0.45, 0.41], size_m: [0.7, 0.75, 0.12]}
      - {shape: box, position_m: [-0.35, 0, 0.6], size_m: [0.2, 2, 0.8]}
      - {shape: box, position_m: [0, 0.9, 0.45], size_m: [0.9, 0.2, 0.5]}
      - {shape: box, position_m: [0, -0.9, 0.45], size_m: [0.9, 0.2, 0.5]}
      - {shape: cylinder, position_m: [0.3, -0.9, 0.025], radius_m: 0.03, length_m: 0.05}
      - {shape: cylinder, position_m: [0.3, 0.9, 0.025], radius_m: 0.03, length_m: 0.05}
  - name: dining_table_1
    class: "dining table"
    instance_id: 4
    position_m: [4.2, 2.2, 0]
    rpy_deg: [0, 0, 90]
    parts:
      - {shape: box, position_m: [0, 0, 0.73], size_m: [1.2, 0.8, 0.04]}
      - {shape: box, position_m: [-0.54, -0.34, 0.355], size_m: [0.06, 0.06, 0.71]}
      - {shape: box, position_m: [-0.54, 0.34, 0.355], size_m: [0.06, 0.06, 0.71]}
      - {shape: box, position_m: [0.54, -0.34, 0.355], size_m: [0.06, 0.06, 0.71]}
      - {shape: box, position_m: [0.54, 0.34, 0.355], size_m: [0.06, 0.06, 0.71]}
  - name: chair_1
    class: chair
    instance_id: 5
    position_m: [3.5, 1.8, 0]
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
    instance_id: 6
    position_m: [3.5, 2.6, 0]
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
    instance_id: 7
    position_m: [4.9, 1.8, 0]
    rpy_deg: [0, 0, 180]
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
    instance_id: 8
    position_m: [4.9, 2.6, 0]
    rpy_deg: [0, 0, 180]
    parts:
      - {shape: box, position_m: [-0.185, -0.185, 0.23], size_m: [0.035, 0.035, 0.46]}
      - {shape: box, position_m: [-0.185, 0.185, 0.23], size_m: [0.035, 0.035, 0.46]}
      - {shape: box, position_m: [0.185, -0.185, 0.23], size_m: [0.035, 0.035, 0.46]}
      - {shape: box, position_m: [0.185, 0.185, 0.23], size_m: [0.035, 0.035, 0.46]}
      - {shape: box, position_m: [0, 0, 0.48], size_m: [0.44, 0.44, 0.04]}
      - {shape: box, position_m: [-0.185, -0.185, 0.71], size_m: [0.035, 0.035, 0.46]}
      - {shape: box, position_m: [-0.185, 0.185, 0.71], size_m: [0.035, 0.035, 0.46]}
      - {shape: box, position_m: [-0.185, 0, 0.84], size_m: [0.03, 0.44, 0.2]}
  - name: bed_1
    class: bed
    instance_id: 9
    position_m: [2, 10.3, 0]
    parts:
      - {shape: box, position_m: [0, 0, 0.2], size_m: [2, 1.4, 0.4]}
      - {shape: box, position_m: [0, 0, 0.5], size_m: [1.95, 1.35, 0.2]}
      - {shape: box, position_m: [-1.03, 0, 0.55], size_m: [0.06, 1.4, 1.1]}
      - {shape: box, position_m: [-0.7, 0, 0.65], size_m: [0.35, 1, 0.12]}
  - name: wardrobe
    class: background
    instance_id: 0
    position_m: [5, 11.65, 0]
    parts:
      - {shape: box, position_m: [0, 0, 1], size_m: [1.8, 0.6, 2]}
  - name: person_1
    class: person
    instance_id: 10
    position_m: [2.85, 10.3, 0.78]
    rpy_deg: [0, -90, 0]
    parts:
      - {shape: capsule, position_m: [0, 0.097, 0.447], radius_m: 0.068, length_m: 0.758}
      - {shape: capsule, position_m: [0, -0.097, 0.447], radius_m: 0.068, length_m: 0.758}
      - {shape: box, position_m: [0, 0, 0.903], size_m: [0.214, 0.35, 0.155]}
      - {shape: capsule, position_m: [0, 0, 1.185], radius_m: 0.155, length_m: 0.291}
      - {shape: capsule, position_m: [0, 0, 1.389], rpy_deg: [90, 0, 0], radius_m: 0.068, length_m: 0.291}
      - {shape: cylinder, position_m: [0, 0, 1.515], radius_m: 0.049, length_m: 0.097}
      - {shape: sphere, position_m: [0.01, 0, 1.613], radius_m: 0.107}
      - {shape: sphere, position_m: [0.087, 0, 1.593], radius_m: 0.024}
      - {shape: capsule, position_m: [0, 0.243, 1.088], rpy_deg: [-6, 0, 0], radius_m: 0.049, length_m: 0.534}
      - {shape: capsule, position_m: [0, -0.243, 1.088], rpy_deg: [6, 0, 0], radius_m: 0.049, length_m: 0.534}
  - name: sink_2
    class: sink
    instance_id: 11
    position_m: [13.7, 4, 0]
    rpy_deg: [0, 0, 180]
    parts:
      - {shape: cylinder, position_m: [0, 0, 0.38], radius_m: 0.08, length_m: 0.76}
      - {shape: box, position_m: [0, 0, 0.662], size_m: [0.42, 0.55, 0.025]}
      - {shape: box, position_m: [0.197, 0, 0.75], size_m: [0.025, 0.55, 0.2]}
      - {shape: box, position_m: [-0.197, 0, 0.75], size_m: [0.025, 0.55, 0.2]}
      - {shape: box, position_m: [0, 0.263, 0.75], size_m: [0.42, 0.025, 0.2]}
      - {shape: box, position_m: [0, -0.263, 0.75], size_m: [0.42, 0.025, 0.2]}
      - {shape: cylinder, position_m: [-0.26, 0, 1], radius_m: 0.02, length_m: 0.3}
      - {shape: capsule, position_m: [-0.17, 0, 1.15], rpy_deg: [0, 90, 0], radius_m: 0.018, length_m: 0.18}
      - {shape: cylinder, position_m: [-0.26, 0.12, 0.89], radius_m: 0.025, length_m: 0.08}
  - name: toilet_1
    class: toilet
    instance_id: 12
    position_m: [13.6, 5.2, 0]
    rpy_deg: [0, 0, 180]
    parts:
      - {shape: box, position_m: [-0.25, 0, 0.6], size_m: [0.2, 0.45, 0.45]}
      - {shape: cylinder, position_m: [0, 0, 0.2], radius_m: 0.14, length_m: 0.4}
      - {shape: cylinder, position_m: [0.05, 0, 0.41], radius_m: 0.2, length_m: 0.04}
  - name: bathtub
    class: background
    instance_id: 0
    position_m: [10, 0.5, 0]
    parts:
      - {shape: box, position_m: [0, 0, 0.3], size_m: [1.8, 0.8, 0.6]}
  - name: desk
    class: "dining table"
    instance_id: 13
    position_m: [10.5, 11.4, 0]
    parts:
      - {shape: box, position_m: [0, 0, 0.73], size_m: [1.6, 0.8, 0.04]}
      - {shape: box, position_m: [-0.74, -0.34, 0.355], size_m: [0.06, 0.06, 0.71]}
      - {shape: box, position_m: [-0.74, 0.34, 0.355], size_m: [0.06, 0.06, 0.71]}
      - {shape: box, position_m: [0.74, -0.34, 0.355], size_m: [0.06, 0.06, 0.71]}
      - {shape: box, position_m: [0.74, 0.34, 0.355], size_m: [0.06, 0.06, 0.71]}
  - name: office_chair
    class: chair
    instance_id: 14
    position_m: [10.5, 10.6, 0]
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
  - name: shelf_1
    class: background
    instance_id: 0
    position_m: [8.2, 9.5, 0]
    parts:
      - {shape: box, position_m: [-0.18, -1.23, 1.1], size_m: [0.04, 0.04, 2.2]}
      - {shape: box, position_m: [-0.18, 1.23, 1.1], size_m: [0.04, 0.04, 2.2]}
      - {shape: box, position_m: [0.18, -1.23, 1.1], size_m: [0.04, 0.04, 2.2]}
      - {shape: box, position_m: [0.18, 1.23, 1.1], size_m: [0.04, 0.04, 2.2]}
      - {shape: box, position_m: [0, 0, 0.1], size_m: [0.4, 2.5, 0.03]}
      - {shape: box, position_m: [0.03, -0.947, 0.289], size_m: [0.28, 0.406, 0.348]}
      - {shape: box, position_m: [-0.047, -0.288, 0.307], size_m: [0.28, 0.435, 0.384]}
      - {shape: box, position_m: [0.04, 0.315, 0.28], size_m: [0.28, 0.486, 0.33]}
      - {shape: box, position_m: [0.004, 0.814, 0.24], size_m: [0.28, 0.367, 0.249]}
      - {shape: box, position_m: [0, 0, 0.613], size_m: [0.4, 2.5, 0.03]}
      - {shape: box, position_m: [-0.022, -1.023, 0.749], size_m: [0.28, 0.253, 0.243]}
      - {shape: box, position_m: [0.03, -0.443, 0.743], size_m: [0.28, 0.441, 0.232]}
      - {shape: box, position_m: [-0.05, 0.058, 0.74], size_m: [0.28, 0.404, 0.225]}
      - {shape: box, position_m: [0.048, 0.636, 0.749], size_m: [0.28, 0.302, 0.243]}
      - {shape: box, position_m: [0, 0, 1.125], size_m: [0.4, 2.5, 0.03]}
      - {shape: box, position_m: [0.004, -0.989, 1.336], size_m: [0.28, 0.322, 0.392]}
      - {shape: box, position_m: [0.019, -0.492, 1.334], size_m: [0.28, 0.301, 0.388]}
      - {shape: box, position_m: [-0.014, 0.139, 1.27], size_m: [0.28, 0.473, 0.26]}
      - {shape: box, position_m: [-0.02, 0.602, 1.247], size_m: [0.28, 0.286, 0.213]}
      - {shape: box, position_m: [0, 0, 1.638], size_m: [0.4, 2.5, 0.03]}
      - {shape: box, position_m: [-0.016, -1.025, 1.82], size_m: [0.28, 0.251, 0.336]}
      - {shape: box, position_m: [-0.018, -0.56, 1.801], size_m: [0.28, 0.455, 0.296]}
      - {shape: box, position_m: [0.048, 0.027, 1.758], size_m: [0.28, 0.426, 0.211]}
      - {shape: box, position_m: [-0.048, 0.513, 1.837], size_m: [0.28, 0.437, 0.369]}
      - {shape: box, position_m: [0, 0, 2.15], size_m: [0.4, 2.5, 0.03]}
  - name: potted_plant_1
    class: "potted plant"
    instance_id: 15
    position_m: [13.4, 8, 0]
    parts:
      - {shape: cylinder, position_m: [0, 0, 0.15], radius_m: 0.15, length_m: 0.3}
      - {shape: cylinder, position_m: [0, 0, 0.65], radius_m: 0.02, length_m: 0.7}
      - {shape: sphere, position_m: [0, 0, 1.1], radius_m: 0.28}
      - {shape: sphere, position_m: [0.12, 0.1, 0.95], radius_m: 0.18}
# Privileged ground truth: the harness's metrics read it, the onboard side never does.
targets:
  - {class: sink, instance_id: 11, position_m: [13.7, 4, 0.8], roi_margin_m: 0.7}
  - {class: person, instance_id: 10, position_m: [2, 10.3, 0.8], roi_margin_m: 0.8}
