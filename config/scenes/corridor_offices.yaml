# SIL scene 'corridor_offices' (written by make_scenes.py; see sim_hil/README.md).
# Own: 22 x 8 x 2.7 m office floor, a 22 m long corridor 1.5 m wide with five offices on each side behind 0.8-0.9 m doors; target: a person lying on the floor of the fourth office to the north.
name: corridor_offices
description: "Own: 22 x 8 x 2.7 m office floor, a 22 m long corridor 1.5 m wide with five offices on each side behind 0.8-0.9 m doors; target: a person lying on the floor of the fourth office to the north."
room: {size_m: [22, 8, 2.7], wall_thickness_m: 0.1, ceiling: true}
start: {position_m: [1, 4.25, 1.2], yaw_deg: 0}
objects:
  - name: wall_corridor_south
    class: background
    instance_id: 0
    position_m: [0, 0, 0]
    parts:
      - {shape: box, position_m: [0.875, 3.5, 1.35], size_m: [1.75, 0.12, 2.7]}
      - {shape: box, position_m: [4.4, 3.5, 1.35], size_m: [3.5, 0.12, 2.7]}
      - {shape: box, position_m: [8.8, 3.5, 1.35], size_m: [3.5, 0.12, 2.7]}
      - {shape: box, position_m: [13.2, 3.5, 1.35], size_m: [3.5, 0.12, 2.7]}
      - {shape: box, position_m: [17.6, 3.5, 1.35], size_m: [3.5, 0.12, 2.7]}
      - {shape: box, position_m: [21.125, 3.5, 1.35], size_m: [1.75, 0.12, 2.7]}
      - {shape: box, position_m: [2.2, 3.5, 2.375], size_m: [0.9, 0.12, 0.65]}
      - {shape: box, position_m: [6.6, 3.5, 2.375], size_m: [0.9, 0.12, 0.65]}
      - {shape: box, position_m: [11, 3.5, 2.375], size_m: [0.9, 0.12, 0.65]}
      - {shape: box, position_m: [15.4, 3.5, 2.375], size_m: [0.9, 0.12, 0.65]}
      - {shape: box, position_m: [19.8, 3.5, 2.375], size_m: [0.9, 0.12, 0.65]}
  - name: wall_corridor_north
    class: background
    instance_id: 0
    position_m: [0, 0, 0]
    parts:
      - {shape: box, position_m: [0.9, 5, 1.35], size_m: [1.8, 0.12, 2.7]}
      - {shape: box, position_m: [4.4, 5, 1.35], size_m: [3.6, 0.12, 2.7]}
      - {shape: box, position_m: [8.8, 5, 1.35], size_m: [3.6, 0.12, 2.7]}
      - {shape: box, position_m: [13.175, 5, 1.35], size_m: [3.55, 0.12, 2.7]}
      - {shape: box, position_m: [17.625, 5, 1.35], size_m: [3.55, 0.12, 2.7]}
      - {shape: box, position_m: [21.1, 5, 1.35], size_m: [1.8, 0.12, 2.7]}
      - {shape: box, position_m: [2.2, 5, 2.375], size_m: [0.8, 0.12, 0.65]}
      - {shape: box, position_m: [6.6, 5, 2.375], size_m: [0.8, 0.12, 0.65]}
      - {shape: box, position_m: [11, 5, 2.375], size_m: [0.8, 0.12, 0.65]}
      - {shape: box, position_m: [15.4, 5, 2.375], size_m: [0.9, 0.12, 0.65]}
      - {shape: box, position_m: [19.8, 5, 2.375], size_m: [0.8, 0.12, 0.65]}
  - name: wall_offices_south_1
    class: background
    instance_id: 0
    position_m: [0, 0, 0]
    parts:
      - {shape: box, position_m: [4.4, 1.75, 1.35], size_m: [0.12, 3.5, 2.7]}
  - name: wall_offices_north_1
    class: background
    instance_id: 0
    position_m: [0, 0, 0]
    parts:
      - {shape: box, position_m: [4.4, 6.5, 1.35], size_m: [0.12, 3, 2.7]}
  - name: wall_offices_south_2
    class: background
    instance_id: 0
    position_m: [0, 0, 0]
    parts:
      - {shape: box, position_m: [8.8, 1.75, 1.35], size_m: [0.12, 3.5, 2.7]}
  - name: wall_offices_north_2
    class: background
    instance_id: 0
    position_m: [0, 0, 0]
    parts:
      - {shape: box, position_m: [8.8, 6.5, 1.35], size_m: [0.12, 3, 2.7]}
  - name: wall_offices_south_3
    class: background
    instance_id: 0
    position_m: [0, 0, 0]
    parts:
      - {shape: box, position_m: [13.2, 1.75, 1.35], size_m: [0.12, 3.5, 2.7]}
  - name: wall_offices_north_3
    class: background
    instance_id: 0
    position_m: [0, 0, 0]
    parts:
      - {shape: box, position_m: [13.2, 6.5, 1.35], size_m: [0.12, 3, 2.7]}
  - name: wall_offices_south_4
    class: background
    instance_id: 0
    position_m: [0, 0, 0]
    parts:
      - {shape: box, position_m: [17.6, 1.75, 1.35], size_m: [0.12, 3.5, 2.7]}
  - name: wall_offices_north_4
    class: background
    instance_id: 0
    position_m: [0, 0, 0]
    parts:
      - {shape: box, position_m: [17.6, 6.5, 1.35], size_m: [0.12, 3, 2.7]}
  - name: desk_s1
    class: "dining table"
    instance_id: 1
    position_m: [2.8, 0.75, 0]
    parts:
      - {shape: box, position_m: [0, 0, 0.73], size_m: [1.6, 0.8, 0.04]}
      - {shape: box, position_m: [-0.74, -0.34, 0.355], size_m: [0.06, 0.06, 0.71]}
      - {shape: box, position_m: [-0.74, 0.34, 0.355], size_m: [0.06, 0.06, 0.71]}
      - {shape: box, position_m: [0.74, -0.34, 0.355], size_m: [0.06, 0.06, 0.71]}
      - {shape: box, position_m: [0.74, 0.34, 0.355], size_m: [0.06, 0.06, 0.71]}
  - name: chair_s1
    class: chair
    instance_id: 2
    position_m: [2.8, 1.45, 0]
    rpy_deg: [0, 0, -104.459]
    parts:
      - {shape: box, position_m: [-0.185, -0.185, 0.23], size_m: [0.035, 0.035, 0.46]}
      - {shape: box, position_m: [-0.185, 0.185, 0.23], size_m: [0.035, 0.035, 0.46]}
      - {shape: box, position_m: [0.185, -0.185, 0.23], size_m: [0.035, 0.035, 0.46]}
      - {shape: box, position_m: [0.185, 0.185, 0.23], size_m: [0.035, 0.035, 0.46]}
      - {shape: box, position_m: [0, 0, 0.48], size_m: [0.44, 0.44, 0.04]}
      - {shape: box, position_m: [-0.185, -0.185, 0.71], size_m: [0.035, 0.035, 0.46]}
      - {shape: box, position_m: [-0.185, 0.185, 0.71], size_m: [0.035, 0.035, 0.46]}
      - {shape: box, position_m: [-0.185, 0, 0.84], size_m: [0.03, 0.44, 0.2]}
  - name: shelf_s1
    class: background
    instance_id: 0
    position_m: [0.3, 1.6, 0]
    parts:
      - {shape: box, position_m: [-0.18, -0.98, 1], size_m: [0.04, 0.04, 2]}
      - {shape: box, position_m: [-0.18, 0.98, 1], size_m: [0.04, 0.04, 2]}
      - {shape: box, position_m: [0.18, -0.98, 1], size_m: [0.04, 0.04, 2]}
      - {shape: box, position_m: [0.18, 0.98, 1], size_m: [0.04, 0.04, 2]}
      - {shape: box, position_m: [0, 0, 0.1], size_m: [0.4, 2, 0.03]}
      - {shape: box, position_m: [0.035, -0.689, 0.283], size_m: [0.28, 0.421, 0.337]}
      - {shape: box, position_m: [-0.027, -0.238, 0.23], size_m: [0.28, 0.308, 0.229]}
      - {shape: box, position_m: [-0.029, 0.254, 0.268], size_m: [0.28, 0.283, 0.306]}
      - {shape: box, position_m: [0.011, 0.683, 0.299], size_m: [0.28, 0.358, 0.368]}
      - {shape: box, position_m: [0, 0, 0.717], size_m: [0.4, 2, 0.03]}
      - {shape: box, position_m: [0.037, -0.741, 0.846], size_m: [0.28, 0.319, 0.229]}
      - {shape: box, position_m: [0.024, -0.143, 0.914], size_m: [0.28, 0.452, 0.365]}
      - {shape: box, position_m: [0.035, 0.547, 0.857], size_m: [0.28, 0.448, 0.251]}
      - {shape: box, position_m: [0, 0, 1.333], size_m: [0.4, 2, 0.03]}
      - {shape: box, position_m: [-0.007, -0.681, 1.505], size_m: [0.28, 0.439, 0.313]}
      - {shape: box, position_m: [-0.038, -0.16, 1.48], size_m: [0.28, 0.357, 0.263]}
      - {shape: box, position_m: [0.019, 0.458, 1.547], size_m: [0.28, 0.45, 0.397]}
      - {shape: box, position_m: [0, 0, 1.95], size_m: [0.4, 2, 0.03]}
  - name: desk_n1
    class: "dining table"
    instance_id: 3
    position_m: [1.9, 7.25, 0]
    parts:
      - {shape: box, position_m: [0, 0, 0.73], size_m: [1.6, 0.8, 0.04]}
      - {shape: box, position_m: [-0.74, -0.34, 0.355], size_m: [0.06, 0.06, 0.71]}
      - {shape: box, position_m: [-0.74, 0.34, 0.355], size_m: [0.06, 0.06, 0.71]}
      - {shape: box, position_m: [0.74, -0.34, 0.355], size_m: [0.06, 0.06, 0.71]}
      - {shape: box, position_m: [0.74, 0.34, 0.355], size_m: [0.06, 0.06, 0.71]}
  - name: chair_n1
    class: chair
    instance_id: 4
    position_m: [1.9, 6.55, 0]
    rpy_deg: [0, 0, 104.905]
    parts:
      - {shape: box, position_m: [-0.185, -0.185, 0.23], size_m: [0.035, 0.035, 0.46]}
      - {shape: box, position_m: [-0.185, 0.185, 0.23], size_m: [0.035, 0.035, 0.46]}
      - {shape: box, position_m: [0.185, -0.185, 0.23], size_m: [0.035, 0.035, 0.46]}
      - {shape: box, position_m: [0.185, 0.185, 0.23], size_m: [0.035, 0.035, 0.46]}
      - {shape: box, position_m: [0, 0, 0.48], size_m: [0.44, 0.44, 0.04]}
      - {shape: box, position_m: [-0.185, -0.185, 0.71], size_m: [0.035, 0.035, 0.46]}
      - {shape: box, position_m: [-0.185, 0.185, 0.71], size_m: [0.035, 0.035, 0.46]}
      - {shape: box, position_m: [-0.185, 0, 0.84], size_m: [0.03, 0.44, 0.2]}
  - name: cabinet_n1
    class: background
    instance_id: 0
    position_m: [3.95, 7.55, 0]
    parts:
      - {shape: box, position_m: [0, 0, 0.65], size_m: [0.8, 0.8, 1.3]}
  - name: desk_s2
    class: "dining table"
    instance_id: 5
    position_m: [7.2, 0.75, 0]
    parts:
      - {shape: box, position_m: [0, 0, 0.73], size_m: [1.6, 0.8, 0.04]}
      - {shape: box, position_m: [-0.74, -0.34, 0.355], size_m: [0.06, 0.06, 0.71]}
      - {shape: box, position_m: [-0.74, 0.34, 0.355], size_m: [0.06, 0.06, 0.71]}
      - {shape: box, position_m: [0.74, -0.34, 0.355], size_m: [0.06, 0.06, 0.71]}
      - {shape: box, position_m: [0.74, 0.34, 0.355], size_m: [0.06, 0.06, 0.71]}
  - name: chair_s2
    class: chair
    instance_id: 6
    position_m: [7.2, 1.45, 0]
    rpy_deg: [0, 0, -111.909]
    parts:
      - {shape: box, position_m: [-0.185, -0.185, 0.23], size_m: [0.035, 0.035, 0.46]}
      - {shape: box, position_m: [-0.185, 0.185, 0.23], size_m: [0.035, 0.035, 0.46]}
      - {shape: box, position_m: [0.185, -0.185, 0.23], size_m: [0.035, 0.035, 0.46]}
      - {shape: box, position_m: [0.185, 0.185, 0.23], size_m: [0.035, 0.035, 0.46]}
      - {shape: box, position_m: [0, 0, 0.48], size_m: [0.44, 0.44, 0.04]}
      - {shape: box, position_m: [-0.185, -0.185, 0.71], size_m: [0.035, 0.035, 0.46]}
      - {shape: box, position_m: [-0.185, 0.185, 0.71], size_m: [0.035, 0.035, 0.46]}
      - {shape: box, position_m: [-0.185, 0, 0.84], size_m: [0.03, 0.44, 0.2]}
  - name: shelf_s2
    class: background
    instance_id: 0
    position_m: [4.7, 1.6, 0]
    parts:
      - {shape: box, position_m: [-0.18, -0.98, 1], size_m: [0.04, 0.04, 2]}
      - {shape: box, position_m: [-0.18, 0.98, 1], size_m: [0.04, 0.04, 2]}
      - {shape: box, position_m: [0.18, -0.98, 1], size_m: [0.04, 0.04, 2]}
      - {shape: box, position_m: [0.18, 0.98, 1], size_m: [0.04, 0.04, 2]}
      - {shape: box, position_m: [0, 0, 0.1], size_m: [0.4, 2, 0.03]}
      - {shape: box, position_m: [-0.032, -0.69, 0.259], size_m: [0.28, 0.419, 0.289]}
      - {shape: box, position_m: [-0.004, -0.2, 0.24], size_m: [0.28, 0.381, 0.251]}
      - {shape: box, position_m: [-0.001, 0.336, 0.228], size_m: [0.28, 0.349, 0.226]}
      - {shape: box, position_m: [0, 0, 0.717], size_m: [0.4, 2, 0.03]}
      - {shape: box, position_m: [-0.013, -0.746, 0.851], size_m: [0.28, 0.309, 0.239]}
      - {shape: box, position_m: [-0.011, -0.32, 0.927], size_m: [0.28, 0.413, 0.391]}
      - {shape: box, position_m: [-0.036, 0.322, 0.836], size_m: [0.28, 0.483, 0.209]}
      - {shape: box, position_m: [0, 0, 1.333], size_m: [0.4, 2, 0.03]}
      - {shape: box, position_m: [-0.034, -0.67, 1.512], size_m: [0.28, 0.46, 0.328]}
      - {shape: box, position_m: [0.03, -0.074, 1.537], size_m: [0.28, 0.467, 0.377]}
      - {shape: box, position_m: [0.022, 0.482, 1.486], size_m: [0.28, 0.463, 0.275]}
      - {shape: box, position_m: [0, 0, 1.95], size_m: [0.4, 2, 0.03]}
  - name: desk_n2
    class: "dining table"
    instance_id: 7
    position_m: [6.3, 7.25, 0]
    parts:
      - {shape: box, position_m: [0, 0, 0.73], size_m: [1.6, 0.8, 0.04]}
      - {shape: box, position_m: [-0.74, -0.34, 0.355], size_m: [0.06, 0.06, 0.71]}
      - {shape: box, position_m: [-0.74, 0.34, 0.355], size_m: [0.06, 0.06, 0.71]}
      - {shape: box, position_m: [0.74, -0.34, 0.355], size_m: [0.06, 0.06, 0.71]}
      - {shape: box, position_m: [0.74, 0.34, 0.355], size_m: [0.06, 0.06, 0.71]}
  - name: chair_n2
    class: chair
    instance_id: 8
    position_m: [6.3, 6.55, 0]
    rpy_deg: [0, 0, 118.278]
    parts:
      - {shape: box, position_m: [-0.185, -0.185, 0.23], size_m: [0.035, 0.035, 0.46]}
      - {shape: box, position_m: [-0.185, 0.185, 0.23], size_m: [0.035, 0.035, 0.46]}
      - {shape: box, position_m: [0.185, -0.185, 0.23], size_m: [0.035, 0.035, 0.46]}
      - {shape: box, position_m: [0.185, 0.185, 0.23], size_m: [0.035, 0.035, 0.46]}
      - {shape: box, position_m: [0, 0, 0.48], size_m: [0.44, 0.44, 0.04]}
      - {shape: box, position_m: [-0.185, -0.185, 0.71], size_m: [0.035, 0.035, 0.46]}
      - {shape: box, position_m: [-0.185, 0.185, 0.71], size_m: [0.035, 0.035, 0.46]}
      - {shape: box, position_m: [-0.185, 0, 0.84], size_m: [0.03, 0.44, 0.2]}
  - name: cabinet_n2
    class: background
    instance_id: 0
    position_m: [8.35, 7.55, 0]
    parts:
      - {shape: box, position_m: [0, 0, 0.65], size_m: [0.8, 0.8, 1.3]}
  - name: desk_s3
    class: "dining table"
    instance_id: 9
    position_m: [11.6, 0.75, 0]
    parts:
      - {shape: box, position_m: [0, 0, 0.73], size_m: [1.6, 0.8, 0.04]}
      - {shape: box, position_m: [-0.74, -0.34, 0.355], size_m: [0.06, 0.06, 0.71]}
      - {shape: box, position_m: [-0.74, 0.34, 0.355], size_m: [0.06, 0.06, 0.71]}
      - {shape: box, position_m: [0.74, -0.34, 0.355], size_m: [0.06, 0.06, 0.71]}
      - {shape: box, position_m: [0.74, 0.34, 0.355], size_m: [0.06, 0.06, 0.71]}
  - name: chair_s3
    class: chair
    instance_id: 10
    position_m: [11.6, 1.45, 0]
    rpy_deg: [0, 0, -83.79]
    parts:
      - {shape: box, position_m: [-0.185, -0.185, 0.23], size_m: [0.035, 0.035, 0.46]}
      - {shape: box, position_m: [-0.185, 0.185, 0.23], size_m: [0.035, 0.035, 0.46]}
      - {shape: box, position_m: [0.185, -0.185, 0.23], size_m: [0.035, 0.035, 0.46]}
      - {shape: box, position_m: [0.185, 0.185, 0.23], size_m: [0.035, 0.035, 0.46]}
      - {shape: box, position_m: [0, 0, 0.48], size_m: [0.44, 0.44, 0.04]}
      - {shape: box, position_m: [-0.185, -0.185, 0.71], size_m: [0.035, 0.035, 0.46]}
      - {shape: box, position_m: [-0.185, 0.185, 0.71], size_m: [0.035, 0.035, 0.46]}
      - {shape: box, position_m: [-0.185, 0, 0.84], size_m: [0.03, 0.44, 0.2]}
  - name: shelf_s3
    class: background
    instance_id: 0
    position_m: [9.1, 1.6, 0]
    parts:
      - {shape: box, position_m: [-0.18, -0.98, 1], size_m: [0.04, 0.04, 2]}
      - {shape: box, position_m: [-0.18, 0.98, 1], size_m: [0.04, 0.04, 2]}
      - {shape: box, position_m: [0.18, -0.98, 1], size_m: [0.04, 0.04, 2]}
      - {shape: box, position_m: [0.18, 0.98, 1], size_m: [0.04, 0.04, 2]}
      - {shape: box, position_m: [0, 0, 0.1], size_m: [0.4, 2, 0.03]}
      - {shape: box, position_m: [0.012, -0.685, 0.236], size_m: [0.28, 0.431, 0.242]}
      - {shape: box, position_m: [0.023, -0.104, 0.251], size_m: [0.28, 0.398, 0.272]}
      - {shape: box, position_m: [0.018, 0.375, 0.231], size_m: [0.28, 0.324, 0.233]}
      - {shape: box, position_m: [0, 0, 0.717], size_m: [0.4, 2, 0.03]}
      - {shape: box, position_m: [0.014, -0.747, 0.839], size_m: [0.28, 0.306, 0.214]}
      - {shape: box, position_m: [-0.006, -0.239, 0.836], size_m: [0.28, 0.386, 0.208]}
      - {shape: box, position_m: [0.05, 0.209, 0.832], size_m: [0.28, 0.273, 0.201]}
      - {shape: box, position_m: [0.01, 0.582, 0.859], size_m: [0.28, 0.325, 0.254]}
      - {shape: box, position_m: [0, 0, 1.333], size_m: [0.4, 2, 0.03]}
      - {shape: box, position_m: [0.033, -0.716, 1.485], size_m: [0.28, 0.367, 0.273]}
      - {shape: box, position_m: [0.047, -0.315, 1.498], size_m: [0.28, 0.334, 0.299]}
      - {shape: box, position_m: [-0.02, 0.19, 1.515], size_m: [0.28, 0.369, 0.334]}
      - {shape: box, position_m: [0.024, 0.618, 1.539], size_m: [0.28, 0.375, 0.382]}
      - {shape: box, position_m: [0, 0, 1.95], size_m: [0.4, 2, 0.03]}
  - name: desk_n3
    class: "dining table"
    instance_id: 11
    position_m: [10.7, 7.25, 0]
    parts:
      - {shape: box, position_m: [0, 0, 0.73], size_m: [1.6, 0.8, 0.04]}
      - {shape: box, position_m: [-0.74, -0.34, 0.355], size_m: [0.06, 0.06, 0.71]}
      - {shape: box, position_m: [-0.74, 0.34, 0.355], size_m: [0.06, 0.06, 0.71]}
      - {shape: box, position_m: [0.74, -0.34, 0.355], size_m: [0.06, 0.06, 0.71]}
      - {shape: box, position_m: [0.74, 0.34, 0.355], size_m: [0.06, 0.06, 0.71]}
  - name: chair_n3
    class: chair
    instance_id: 12
    position_m: [10.7, 6.55, 0]
    rpy_deg: [0, 0, 101.043]
    parts:
      - {shape: box, position_m: [-0.185, -0.185, 0.23], size_m: [0.035, 0.035, 0.46]}
      - {shape: box, position_m: [-0.185, 0.185, 0.23], size_m: [0.035, 0.035, 0.46]}
      - {shape: box, position_m: [0.185, -0.185, 0.23], size_m: [0.035, 0.035, 0.46]}
      - {shape: box, position_m: [0.185, 0.185, 0.23], size_m: [0.035, 0.035, 0.46]}
      - {shape: box, position_m: [0, 0, 0.48], size_m: [0.44, 0.44, 0.04]}
      - {shape: box, position_m: [-0.185, -0.185, 0.71], size_m: [0.035, 0.035, 0.46]}
      - {shape: box, position_m: [-0.185, 0.185, 0.71], size_m: [0.035, 0.035, 0.46]}
      - {shape: box, position_m: [-0.185, 0, 0.84], size_m: [0.03, 0.44, 0.2]}
  - name: cabinet_n3
    class: background
    instance_id: 0
    position_m: [12.75, 7.55, 0]
    parts:
      - {shape: box, position_m: [0, 0, 0.65], size_m: [0.8, 0.8, 1.3]}
  - name: desk_s4
    class: "dining table"
    instance_id: 13
    position_m: [16, 0.75, 0]
    parts:
      - {shape: box, position_m: [0, 0, 0.73], size_m: [1.6, 0.8, 0.04]}
      - {shape: box, position_m: [-0.74, -0.34, 0.355], size_m: [0.06, 0.06, 0.71]}
      - {shape: box, position_m: [-0.74, 0.34, 0.355], size_m: [0.06, 0.06, 0.71]}
      - {shape: box, position_m: [0.74, -0.34, 0.355], size_m: [0.06, 0.06, 0.71]}
      - {shape: box, position_m: [0.74, 0.34, 0.355], size_m: [0.06, 0.06, 0.71]}
  - name: chair_s4
    class: chair
    instance_id: 14
    position_m: [16, 1.45, 0]
    rpy_deg: [0, 0, -69.053]
    parts:
      - {shape: box, position_m: [-0.185, -0.185, 0.23], size_m: [0.035, 0.035, 0.46]}
      - {shape: box, position_m: [-0.185, 0.185, 0.23], size_m: [0.035, 0.035, 0.46]}
      - {shape: box, position_m: [0.185, -0.185, 0.23], size_m: [0.035, 0.035, 0.46]}
      - {shape: box, position_m: [0.185, 0.185, 0.23], size_m: [0.035, 0.035, 0.46]}
      - {shape: box, position_m: [0, 0, 0.48], size_m: [0.44, 0.44, 0.04]}
      - {shape: box, position_m: [-0.185, -0.185, 0.71], size_m: [0.035, 0.035, 0.46]}
      - {shape: box, position_m: [-0.185, 0.185, 0.71], size_m: [0.035, 0.035, 0.46]}
      - {shape: box, position_m: [-0.185, 0, 0.84], size_m: [0.03, 0.44, 0.2]}
  - name: shelf_s4
    class: background
    instance_id: 0
    position_m: [13.5, 1.6, 0]
    parts:
      - {shape: box, position_m: [-0.18, -0.98, 1], size_m: [0.04, 0.04, 2]}
      - {shape: box, position_m: [-0.18, 0.98, 1], size_m: [0.04, 0.04, 2]}
      - {shape: box, position_m: [0.18, -0.98, 1], size_m: [0.04, 0.04, 2]}
      - {shape: box, position_m: [0.18, 0.98, 1], size_m: [0.04, 0.04, 2]}
      - {shape: box, position_m: [0, 0, 0.1], size_m: [0.4, 2, 0.03]}
      - {shape: box, position_m: [-0.014, -0.743, 0.274], size_m: [0.28, 0.315, 0.318]}
      - {shape: box, position_m: [-0.015, -0.326, 0.235], size_m: [0.28, 0.322, 0.241]}
      - {shape: box, position_m: [0.026, 0.068, 0.224], size_m: [0.28, 0.349, 0.217]}
      - {shape: box, position_m: [-0.031, 0.538, 0.292], size_m: [0.28, 0.251, 0.355]}
      - {shape: box, position_m: [0, 0, 0.717], size_m: [0.4, 2, 0.03]}
      - {shape: box, position_m: [-0.021, -0.706, 0.865], size_m: [0.28, 0.389, 0.267]}
      - {shape: box, position_m: [-0.039, -0.232, 0.918], size_m: [0.28, 0.284, 0.373]}
      - {shape: box, position_m: [-0.011, 0.277, 0.862], size_m: [0.28, 0.305, 0.261]}
      - {shape: box, position_m: [-0.006, 0.627, 0.868], size_m: [0.28, 0.282, 0.272]}
      - {shape: box, position_m: [0, 0, 1.333], size_m: [0.4, 2, 0.03]}
      - {shape: box, position_m: [0.004, -0.651, 1.453], size_m: [0.28, 0.497, 0.209]}
      - {shape: box, position_m: [0.039, -0.101, 1.481], size_m: [0.28, 0.451, 0.265]}
      - {shape: box, position_m: [-0.025, 0.424, 1.449], size_m: [0.28, 0.281, 0.201]}
      - {shape: box, position_m: [0, 0, 1.95], size_m: [0.4, 2, 0.03]}
  - name: desk_n4
    class: "dining table"
    instance_id: 15
    position_m: [15.1, 7.25, 0]
    parts:
      - {shape: box, position_m: [0, 0, 0.73], size_m: [1.6, 0.8, 0.04]}
      - {shape: box, position_m: [-0.74, -0.34, 0.355], size_m: [0.06, 0.06, 0.71]}
      - {shape: box, position_m: [-0.74, 0.34, 0.355], size_m: [0.06, 0.06, 0.71]}
      - {shape: box, position_m: [0.74, -0.34, 0.355], size_m: [0.06, 0.06, 0.71]}
      - {shape: box, position_m: [0.74, 0.34, 0.355], size_m: [0.06, 0.06, 0.71]}
  - name: cabinet_n4
    class: background
    instance_id: 0
    position_m: [17.15, 7.55, 0]
    parts:
      - {shape: box, position_m: [0, 0, 0.65], size_m: [0.8, 0.8, 1.3]}
  - name: desk_s5
    class: "dining table"
    instance_id: 16
    position_m: [20.4, 0.75, 0]
    parts:
      - {shape: box, position_m: [0, 0, 0.73], size_m: [1.6, 0.8, 0.04]}
      - {shape: box, position_m: [-0.74, -0.34, 0.355], size_m: [0.06, 0.06, 0.71]}
      - {shape: box, position_m: [-0.74, 0.34, 0.355], size_m: [0.06, 0.06, 0.71]}
      - {shape: box, position_m: [0.74, -0.34, 0.355], size_m: [0.06, 0.06, 0.71]}
      - {shape: box, position_m: [0.74, 0.34, 0.355], size_m: [0.06, 0.06, 0.71]}
  - name: chair_s5
    class: chair
    instance_id: 17
    position_m: [20.4, 1.45, 0]
    rpy_deg: [0, 0, -111.015]
    parts:
      - {shape: box, position_m: [-0.185, -0.185, 0.23], size_m: [0.035, 0.035, 0.46]}
      - {shape: box, position_m: [-0.185, 0.185, 0.23], size_m: [0.035, 0.035, 0.46]}
      - {shape: box, position_m: [0.185, -0.185, 0.23], size_m: [0.035, 0.035, 0.46]}
      - {shape: box, position_m: [0.185, 0.185, 0.23], size_m: [0.035, 0.035, 0.46]}
      - {shape: box, position_m: [0, 0, 0.48], size_m: [0.44, 0.44, 0.04]}
      - {shape: box, position_m: [-0.185, -0.185, 0.71], size_m: [0.035, 0.035, 0.46]}
      - {shape: box, position_m: [-0.185, 0.185, 0.71], size_m: [0.035, 0.035, 0.46]}
      - {shape: box, position_m: [-0.185, 0, 0.84], size_m: [0.03, 0.44, 0.2]}
  - name: shelf_s5
    class: background
    instance_id: 0
    position_m: [17.9, 1.6, 0]
    parts:
      - {shape: box, position_m: [-0.18, -0.98, 1], size_m: [0.04, 0.04, 2]}
      - {shape: box, position_m: [-0.18, 0.98, 1], size_m: [0.04, 0.04, 2]}
      - {shape: box, position_m: [0.18, -0.98, 1], size_m: [0.04, 0.04, 2]}
      - {shape: box, position_m: [0.18, 0.98, 1], size_m: [0.04, 0.04, 2]}
      - {shape: box, position_m: [0, 0, 0.1], size_m: [0.4, 2, 0.03]}
      - {shape: box, position_m: [-0.016, -0.715, 0.252], size_m: [0.28, 0.37, 0.274]}
      - {shape: box, position_m: [0.017, -0.168, 0.287], size_m: [0.28, 0.303, 0.344]}
      - {shape: box, position_m: [-0.006, 0.411, 0.307], size_m: [0.28, 0.38, 0.384]}
      - {shape: box, position_m: [0, 0, 0.717], size_m: [0.4, 2, 0.03]}
      - {shape: box, position_m: [0.04, -0.697, 0.916], size_m: [0.28, 0.405, 0.368]}
      - {shape: box, position_m: [0.031, -0.28, 0.885], size_m: [0.28, 0.284, 0.307]}
      - {shape: box, position_m: [-0.02, 0.182, 0.928], size_m: [0.28, 0.325, 0.392]}
      - {shape: box, position_m: [0.023, 0.543, 0.835], size_m: [0.28, 0.263, 0.206]}
      - {shape: box, position_m: [0, 0, 1.333], size_m: [0.4, 2, 0.03]}
      - {shape: box, position_m: [0.05, -0.685, 1.535], size_m: [0.28, 0.429, 0.373]}
      - {shape: box, position_m: [0.033, -0.081, 1.511], size_m: [0.28, 0.356, 0.324]}
      - {shape: box, position_m: [-0.039, 0.451, 1.525], size_m: [0.28, 0.323, 0.352]}
      - {shape: box, position_m: [0, 0, 1.95], size_m: [0.4, 2, 0.03]}
  - name: desk_n5
    class: "dining table"
    instance_id: 18
    position_m: [19.5, 7.25, 0]
    parts:
      - {shape: box, position_m: [0, 0, 0.73], size_m: [1.6, 0.8, 0.04]}
      - {shape: box, position_m: [-0.74, -0.34, 0.355], size_m: [0.06, 0.06, 0.71]}
      - {shape: box, position_m: [-0.74, 0.34, 0.355], size_m: [0.06, 0.06, 0.71]}
      - {shape: box, position_m: [0.74, -0.34, 0.355], size_m: [0.06, 0.06, 0.71]}
      - {shape: box, position_m: [0.74, 0.34, 0.355], size_m: [0.06, 0.06, 0.71]}
  - name: chair_n5
    class: chair
    instance_id: 19
    position_m: [19.5, 6.55, 0]
    rpy_deg: [0, 0, 119.768]
    parts:
      - {shape: box, position_m: [-0.185, -0.185, 0.23], size_m: [0.035, 0.035, 0.46]}
      - {shape: box, position_m: [-0.185, 0.185, 0.23], size_m: [0.035, 0.035, 0.46]}
      - {shape: box, position_m: [0.185, -0.185, 0.23], size_m: [0.035, 0.035, 0.46]}
      - {shape: box, position_m: [0.185, 0.185, 0.23], size_m: [0.035, 0.035, 0.46]}
      - {shape: box, position_m: [0, 0, 0.48], size_m: [0.44, 0.44, 0.04]}
      - {shape: box, position_m: [-0.185, -0.185, 0.71], size_m: [0.035, 0.035, 0.46]}
      - {shape: box, position_m: [-0.185, 0.185, 0.71], size_m: [0.035, 0.035, 0.46]}
      - {shape: box, position_m: [-0.185, 0, 0.84], size_m: [0.03, 0.44, 0.2]}
  - name: cabinet_n5
    class: background
    instance_id: 0
    position_m: [21.55, 7.55, 0]
    parts:
      - {shape: box, position_m: [0, 0, 0.65], size_m: [0.8, 0.8, 1.3]}
  - name: person_1
    class: person
    instance_id: 20
    position_m: [14.6, 6.4, 0.16]
    rpy_deg: [0, -90, 160]
    parts:
      - {shape: capsule, position_m: [0, 0.1, 0.46], radius_m: 0.07, length_m: 0.78}
      - {shape: capsule, position_m: [0, -0.1, 0.46], radius_m: 0.07, length_m: 0.78}
      - {shape: box, position_m: [0, 0, 0.93], size_m: [0.22, 0.36, 0.16]}
      - {shape: capsule, position_m: [0, 0, 1.22], radius_m: 0.16, length_m: 0.3}
      - {shape: capsule, position_m: [0, 0, 1.43], rpy_deg: [90, 0, 0], radius_m: 0.07, length_m: 0.3}
      - {shape: cylinder, position_m: [0, 0, 1.56], radius_m: 0.05, length_m: 0.1}
      - {shape: sphere, position_m: [0.01, 0, 1.66], radius_m: 0.11}
      - {shape: sphere, position_m: [0.09, 0, 1.64], radius_m: 0.025}
      - {shape: capsule, position_m: [0, 0.25, 1.12], rpy_deg: [-6, 0, 0], radius_m: 0.05, length_m: 0.55}
      - {shape: capsule, position_m: [0, -0.25, 1.12], rpy_deg: [6, 0, 0], radius_m: 0.05, length_m: 0.55}
  - name: chair_n4
    class: chair
    instance_id: 21
    position_m: [13.6, 6.6, 0.22]
    rpy_deg: [85, 0, 20]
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
    instance_id: 22
    position_m: [11, 3.8, 0]
    parts:
      - {shape: cylinder, position_m: [0, 0, 0.15], radius_m: 0.15, length_m: 0.3}
      - {shape: cylinder, position_m: [0, 0, 0.55], radius_m: 0.02, length_m: 0.5}
      - {shape: sphere, position_m: [0, 0, 0.9], radius_m: 0.28}
      - {shape: sphere, position_m: [0.12, 0.1, 0.75], radius_m: 0.18}
  - name: potted_plant_2
    class: "potted plant"
    instance_id: 23
    position_m: [21.6, 4.7, 0]
    parts:
      - {shape: cylinder, position_m: [0, 0, 0.15], radius_m: 0.15, length_m: 0.3}
      - {shape: cylinder, position_m: [0, 0, 0.65], radius_m: 0.02, length_m: 0.7}
      - {shape: sphere, position_m: [0, 0, 1.1], radius_m: 0.28}
      - {shape: sphere, position_m: [0.12, 0.1, 0.95], radius_m: 0.18}
# Privileged ground truth: the harness's metrics read it, the onboard side never does.
targets:
  - {class: person, instance_id: 20, position_m: [15.4, 6.1, 0.2], roi_margin_m: 0.8}
