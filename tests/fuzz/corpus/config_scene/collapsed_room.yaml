# SIL scene 'collapsed_room' (written by make_scenes.py; see sim_hil/README.md).
# Paper 4.1: 10 x 10 x 2.5 m collapsed room, furniture, industrial tools, fallen beams and rubble; a standing person among the obstacles, out of view from the start pose.
name: collapsed_room
description: "Paper 4.1: 10 x 10 x 2.5 m collapsed room, furniture, industrial tools, fallen beams and rubble; a standing person among the obstacles, out of view from the start pose."
room: {size_m: [10, 10, 2.5], wall_thickness_m: 0.1, ceiling: true}
start: {position_m: [1.5, 1.5, 1.2], yaw_deg: 225}
objects:
  - name: person_1
    class: person
    instance_id: 1
    position_m: [7.3, 7.4, 0]
    rpy_deg: [0, 0, 200]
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
  - name: fallen_beam_1
    class: background
    instance_id: 0
    position_m: [6.2, 6.6, 0.7]
    rpy_deg: [0, 18, 60]
    parts:
      - {shape: box, position_m: [0, 0, 0], size_m: [3.2, 0.2, 0.3]}
  - name: fallen_beam_2
    class: background
    instance_id: 0
    position_m: [8.3, 6, 0.35]
    rpy_deg: [8, -6, 100]
    parts:
      - {shape: box, position_m: [0, 0, 0], size_m: [2.6, 0.18, 0.27]}
  - name: fallen_beam_3
    class: background
    instance_id: 0
    position_m: [4.5, 8.4, 0.95]
    rpy_deg: [0, 22, -15]
    parts:
      - {shape: box, position_m: [0, 0, 0], size_m: [3.6, 0.22, 0.33]}
  - name: rubble_1
    class: background
    instance_id: 0
    position_m: [6.4, 8.2, 0]
    parts:
      - {shape: box, position_m: [-0.707, 0.012, 0.092], rpy_deg: [-17.103, 1.435, 65.824], size_m: [0.213, 0.145, 0.184]}
      - {shape: box, position_m: [-0.602, -0.443, 0.05], rpy_deg: [-16.371, -3.019, 148.833], size_m: [0.113, 0.23, 0.073]}
      - {shape: box, position_m: [0.574, -0.337, 0.125], rpy_deg: [-4.133, 19.05, 8.385], size_m: [0.32, 0.384, 0.17]}
      - {shape: box, position_m: [0.222, -0.204, 0.068], rpy_deg: [12.645, -12.771, 104.688], size_m: [0.15, 0.135, 0.119]}
      - {shape: box, position_m: [-0.297, 0.137, 0.045], rpy_deg: [-11.762, 7.216, 76.967], size_m: [0.292, 0.119, 0.071]}
      - {shape: box, position_m: [0.04, 0.6, 0.119], rpy_deg: [7.96, -10.236, 103.396], size_m: [0.259, 0.19, 0.211]}
      - {shape: box, position_m: [-0.557, -0.018, 0.133], rpy_deg: [-15.277, -3.275, 136.285], size_m: [0.355, 0.186, 0.246]}
      - {shape: box, position_m: [0.312, 0.151, 0.101], rpy_deg: [2.921, 15.019, 56.475], size_m: [0.114, 0.3, 0.205]}
      - {shape: box, position_m: [-0.703, 0.322, 0.123], rpy_deg: [17.787, -1.036, 119.547], size_m: [0.303, 0.237, 0.22]}
      - {shape: box, position_m: [-0.764, -0.061, 0.129], rpy_deg: [-8.616, -4.568, 120.357], size_m: [0.326, 0.398, 0.216]}
      - {shape: box, position_m: [-0.174, 0.594, 0.046], rpy_deg: [10.729, -14.826, 44.571], size_m: [0.159, 0.135, 0.071]}
      - {shape: box, position_m: [-0.355, -0.136, 0.102], rpy_deg: [15.335, 12.771, 155.517], size_m: [0.128, 0.235, 0.164]}
      - {shape: box, position_m: [-0.427, -0.024, 0.163], rpy_deg: [-13.963, -12.951, 41.752], size_m: [0.226, 0.365, 0.242]}
      - {shape: box, position_m: [0.725, 0.305, 0.029], rpy_deg: [-3.242, -5.23, 101.941], size_m: [0.306, 0.179, 0.061]}
  - name: rubble_2
    class: background
    instance_id: 0
    position_m: [8.6, 8.6, 0]
    parts:
      - {shape: box, position_m: [0.449, 0.357, 0.147], rpy_deg: [-17.84, 15.981, 140.395], size_m: [0.28, 0.285, 0.188]}
      - {shape: box, position_m: [-0.349, -0.405, 0.063], rpy_deg: [5.372, -17.51, 12.123], size_m: [0.237, 0.22, 0.08]}
      - {shape: box, position_m: [-0.569, 0.449, 0.052], rpy_deg: [-13.949, -15.941, 65.45], size_m: [0.219, 0.116, 0.06]}
      - {shape: box, position_m: [0.419, 0.592, 0.056], rpy_deg: [-6.104, -5.433, 22.112], size_m: [0.315, 0.145, 0.108]}
      - {shape: box, position_m: [0.395, -0.406, 0.064], rpy_deg: [-15.912, -6.295, 47.656], size_m: [0.263, 0.245, 0.076]}
      - {shape: box, position_m: [0.034, 0.574, 0.106], rpy_deg: [-14.136, 1.727, 4.868], size_m: [0.108, 0.385, 0.16]}
      - {shape: box, position_m: [0.039, 0.335, 0.093], rpy_deg: [-5.332, -13.318, 138.949], size_m: [0.402, 0.309, 0.11]}
      - {shape: box, position_m: [0.382, 0.288, 0.131], rpy_deg: [19.397, 14.105, 145.094], size_m: [0.215, 0.167, 0.214]}
      - {shape: box, position_m: [-0.289, 0.231, 0.105], rpy_deg: [-18.841, -18.883, 50.295], size_m: [0.179, 0.255, 0.128]}
      - {shape: box, position_m: [-0.335, -0.328, 0.192], rpy_deg: [19.522, 18.2, 65.634], size_m: [0.435, 0.234, 0.238]}
  - name: rubble_3
    class: background
    instance_id: 0
    position_m: [3.2, 4.2, 0]
    parts:
      - {shape: box, position_m: [0.275, 0.539, 0.105], rpy_deg: [16.012, 13.617, 86.305], size_m: [0.169, 0.161, 0.179]}
      - {shape: box, position_m: [-0.579, 0.52, 0.132], rpy_deg: [11.292, 10.006, 86.046], size_m: [0.13, 0.298, 0.233]}
      - {shape: box, position_m: [0.405, -0.594, 0.121], rpy_deg: [-4.166, -3.945, 170.423], size_m: [0.216, 0.34, 0.245]}
      - {shape: box, position_m: [0.865, 0.283, 0.123], rpy_deg: [12.26, -14.153, 148.772], size_m: [0.144, 0.145, 0.232]}
      - {shape: box, position_m: [0.048, 0.781, 0.095], rpy_deg: [-19.43, 18.836, 116.941], size_m: [0.223, 0.265, 0.085]}
      - {shape: box, position_m: [-0.467, 0.156, 0.142], rpy_deg: [-11.558, -9.927, 52.734], size_m: [0.252, 0.362, 0.217]}
      - {shape: box, position_m: [0.15, 0.728, 0.062], rpy_deg: [16.401, -5.849, 82.469], size_m: [0.191, 0.226, 0.085]}
      - {shape: box, position_m: [-0.108, -0.57, 0.064], rpy_deg: [1.273, 0.94, 3.367], size_m: [0.247, 0.375, 0.155]}
      - {shape: box, position_m: [-0.313, 0.033, 0.037], rpy_deg: [-1.06, 9.008, 100.166], size_m: [0.101, 0.34, 0.093]}
      - {shape: box, position_m: [0.49, 0.014, 0.052], rpy_deg: [2.412, -10.06, 49.845], size_m: [0.294, 0.335, 0.08]}
      - {shape: box, position_m: [0.022, 0.347, 0.114], rpy_deg: [-2.27, 4.501, 91], size_m: [0.297, 0.328, 0.233]}
      - {shape: box, position_m: [0.796, -0.433, 0.108], rpy_deg: [17.66, 7.969, 157.776], size_m: [0.258, 0.26, 0.151]}
  - name: rubble_4
    class: background
    instance_id: 0
    position_m: [7, 3, 0]
    parts:
      - {shape: box, position_m: [-0.513, -0.311, 0.168], rpy_deg: [-14.515, -15.135, 79.581], size_m: [0.296, 0.383, 0.22]}
      - {shape: box, position_m: [0.192, -0.428, 0.133], rpy_deg: [15.881, -13.822, 128.902], size_m: [0.126, 0.301, 0.209]}
      - {shape: box, position_m: [0.588, 0.399, 0.103], rpy_deg: [18.1, -4.07, 87.707], size_m: [0.409, 0.39, 0.102]}
      - {shape: box, position_m: [0.267, -0.577, 0.086], rpy_deg: [-6.435, -12.17, 57.335], size_m: [0.157, 0.229, 0.158]}
      - {shape: box, position_m: [-0.523, 0.582, 0.038], rpy_deg: [-6.74, 4.957, 92.207], size_m: [0.294, 0.232, 0.063]}
      - {shape: box, position_m: [-0.275, -0.445, 0.107], rpy_deg: [-9.377, -18.416, 140.22], size_m: [0.376, 0.392, 0.08]}
      - {shape: box, position_m: [0.085, 0.241, 0.144], rpy_deg: [-9.656, -14.025, 165.451], size_m: [0.248, 0.373, 0.216]}
      - {shape: box, position_m: [0.161, 0.362, 0.093], rpy_deg: [-2.987, -17.103, 168.903], size_m: [0.131, 0.117, 0.191]}
  - name: workbench_1
    class: background
    instance_id: 0
    position_m: [9.35, 4.5, 0]
    rpy_deg: [0, 0, 180]
    parts:
      - {shape: box, position_m: [0, 0, 0.87], size_m: [0.7, 1.8, 0.06]}
      - {shape: box, position_m: [0, 0, 0.2], size_m: [0.6, 1.7, 0.03]}
      - {shape: box, position_m: [-0.3, -0.85, 0.42], size_m: [0.06, 0.06, 0.84]}
      - {shape: box, position_m: [-0.3, 0.85, 0.42], size_m: [0.06, 0.06, 0.84]}
      - {shape: box, position_m: [0.3, -0.85, 0.42], size_m: [0.06, 0.06, 0.84]}
      - {shape: box, position_m: [0.3, 0.85, 0.42], size_m: [0.06, 0.06, 0.84]}
      - {shape: box, position_m: [0.2, 0.6, 0.98], size_m: [0.15, 0.2, 0.1]}
      - {shape: box, position_m: [0, -0.3, 1.02], size_m: [0.3, 0.5, 0.18]}
      - {shape: cylinder, position_m: [0, -0.3, 1.16], rpy_deg: [90, 0, 0], radius_m: 0.015, length_m: 0.3}
  - name: gas_cylinders_1
    class: background
    instance_id: 0
    position_m: [9.5, 8.8, 0]
    rpy_deg: [0, 0, 90]
    parts:
      - {shape: cylinder, position_m: [0, -0.3, 0.65], radius_m: 0.12, length_m: 1.3}
      - {shape: sphere, position_m: [0, -0.3, 1.3], radius_m: 0.12}
      - {shape: cylinder, position_m: [0, -0.3, 1.45], radius_m: 0.03, length_m: 0.12}
      - {shape: cylinder, position_m: [0, 0, 0.65], radius_m: 0.12, length_m: 1.3}
      - {shape: sphere, position_m: [0, 0, 1.3], radius_m: 0.12}
      - {shape: cylinder, position_m: [0, 0, 1.45], radius_m: 0.03, length_m: 0.12}
      - {shape: cylinder, position_m: [0, 0.3, 0.65], radius_m: 0.12, length_m: 1.3}
      - {shape: sphere, position_m: [0, 0.3, 1.3], radius_m: 0.12}
      - {shape: cylinder, position_m: [0, 0.3, 1.45], radius_m: 0.03, length_m: 0.12}
  - name: drill_press_1
    class: background
    instance_id: 0
    position_m: [5.6, 9.55, 0]
    rpy_deg: [0, 0, -90]
    parts:
      - {shape: box, position_m: [0, 0, 0.03], size_m: [0.5, 0.4, 0.06]}
      - {shape: cylinder, position_m: [-0.15, 0, 0.85], radius_m: 0.05, length_m: 1.6}
      - {shape: box, position_m: [0, 0, 1.55], size_m: [0.5, 0.25, 0.3]}
      - {shape: box, position_m: [0.05, 0, 0.8], size_m: [0.3, 0.3, 0.04]}
      - {shape: cylinder, position_m: [0.15, 0, 1.3], radius_m: 0.02, length_m: 0.2}
  - name: shelf_1
    class: background
    instance_id: 0
    position_m: [0.3, 6, 0]
    parts:
      - {shape: box, position_m: [-0.23, -1.18, 1], size_m: [0.04, 0.04, 2]}
      - {shape: box, position_m: [-0.23, 1.18, 1], size_m: [0.04, 0.04, 2]}
      - {shape: box, position_m: [0.23, -1.18, 1], size_m: [0.04, 0.04, 2]}
      - {shape: box, position_m: [0.23, 1.18, 1], size_m: [0.04, 0.04, 2]}
      - {shape: box, position_m: [0, 0, 0.1], size_m: [0.5, 2.4, 0.03]}
      - {shape: box, position_m: [-0.043, -0.965, 0.301], size_m: [0.38, 0.271, 0.371]}
      - {shape: box, position_m: [0.005, -0.425, 0.249], size_m: [0.38, 0.363, 0.268]}
      - {shape: box, position_m: [0.003, 0.151, 0.228], size_m: [0.38, 0.317, 0.226]}
      - {shape: box, position_m: [-0.045, 0.546, 0.231], size_m: [0.38, 0.277, 0.232]}
      - {shape: box, position_m: [0.026, 0.939, 0.246], size_m: [0.38, 0.328, 0.261]}
      - {shape: box, position_m: [0, 0, 0.717], size_m: [0.5, 2.4, 0.03]}
      - {shape: box, position_m: [-0.015, -0.912, 0.849], size_m: [0.38, 0.375, 0.236]}
      - {shape: box, position_m: [0.023, -0.515, 0.833], size_m: [0.38, 0.313, 0.203]}
      - {shape: box, position_m: [0.043, -0.05, 0.879], size_m: [0.38, 0.297, 0.295]}
      - {shape: box, position_m: [0, 0.397, 0.875], size_m: [0.38, 0.455, 0.286]}
      - {shape: box, position_m: [0, 0, 1.333], size_m: [0.5, 2.4, 0.03]}
      - {shape: box, position_m: [0.019, -0.926, 1.499], size_m: [0.38, 0.348, 0.301]}
      - {shape: box, position_m: [0.021, -0.337, 1.532], size_m: [0.38, 0.336, 0.366]}
      - {shape: box, position_m: [-0.045, 0.183, 1.483], size_m: [0.38, 0.351, 0.27]}
      - {shape: box, position_m: [-0.024, 0.569, 1.522], size_m: [0.38, 0.268, 0.348]}
      - {shape: box, position_m: [0.037, 0.921, 1.532], size_m: [0.38, 0.271, 0.368]}
      - {shape: box, position_m: [0, 0, 1.95], size_m: [0.5, 2.4, 0.03]}
  - name: shelf_2
    class: background
    instance_id: 0
    position_m: [5.2, 5, 0.07]
    rpy_deg: [0, 12, 90]
    parts:
      - {shape: box, position_m: [-0.23, -0.88, 0.95], size_m: [0.04, 0.04, 1.9]}
      - {shape: box, position_m: [-0.23, 0.88, 0.95], size_m: [0.04, 0.04, 1.9]}
      - {shape: box, position_m: [0.23, -0.88, 0.95], size_m: [0.04, 0.04, 1.9]}
      - {shape: box, position_m: [0.23, 0.88, 0.95], size_m: [0.04, 0.04, 1.9]}
      - {shape: box, position_m: [0, 0, 0.1], size_m: [0.5, 1.8, 0.03]}
      - {shape: box, position_m: [-0.021, -0.64, 0.239], size_m: [0.38, 0.32, 0.248]}
      - {shape: box, position_m: [-0.024, -0.193, 0.26], size_m: [0.38, 0.289, 0.289]}
      - {shape: box, position_m: [-0.026, 0.441, 0.27], size_m: [0.38, 0.493, 0.309]}
      - {shape: box, position_m: [0, 0, 0.683], size_m: [0.5, 1.8, 0.03]}
      - {shape: box, position_m: [-0.05, -0.636, 0.834], size_m: [0.38, 0.327, 0.271]}
      - {shape: box, position_m: [-0.03, -0.162, 0.849], size_m: [0.38, 0.369, 0.301]}
      - {shape: box, position_m: [-0.041, 0.299, 0.825], size_m: [0.38, 0.251, 0.253]}
      - {shape: box, position_m: [0, 0, 1.267], size_m: [0.5, 1.8, 0.03]}
      - {shape: box, position_m: [-0.02, -0.67, 1.384], size_m: [0.38, 0.26, 0.204]}
      - {shape: box, position_m: [0.025, -0.245, 1.435], size_m: [0.38, 0.396, 0.306]}
      - {shape: box, position_m: [-0.011, 0.349, 1.47], size_m: [0.38, 0.429, 0.376]}
      - {shape: box, position_m: [0, 0, 1.85], size_m: [0.5, 1.8, 0.03]}
  - name: couch_1
    class: couch
    instance_id: 2
    position_m: [2, 8.6, 0]
    rpy_deg: [0, 0, -60]
    parts:
      - {shape: box, position_m: [0, 0, 0.2], size_m: [0.9, 2, 0.3]}
      - {shape: box, position_m: [0.05, 0.45, 0.41], size_m: [0.7, 0.75, 0.12]}
      - {shape: box, position_m: [0.05, -0.45, 0.41], size_m: [0.7, 0.75, 0.12]}
      - {shape: box, position_m: [-0.35, 0, 0.6], size_m: [0.2, 2, 0.8]}
      - {shape: box, position_m: [0, 0.9, 0.45], size_m: [0.9, 0.2, 0.5]}
      - {shape: box, position_m: [0, -0.9, 0.45], size_m: [0.9, 0.2, 0.5]}
      - {shape: cylinder, position_m: [0.3, -0.9, 0.025], radius_m: 0.03, length_m: 0.05}
      - {shape: cylinder, position_m: [0.3, 0.9, 0.025], radius_m: 0.03, length_m: 0.05}
  - name: table_1
    class: "dining table"
    instance_id: 3
    position_m: [3.5, 6.6, 0.06]
    rpy_deg: [9, 0, 25]
    parts:
      - {shape: box, position_m: [0, 0, 0.73], size_m: [1.4, 0.8, 0.04]}
      - {shape: box, position_m: [-0.64, -0.34, 0.355], size_m: [0.06, 0.06, 0.71]}
      - {shape: box, position_m: [-0.64, 0.34, 0.355], size_m: [0.06, 0.06, 0.71]}
      - {shape: box, position_m: [0.64, -0.34, 0.355], size_m: [0.06, 0.06, 0.71]}
      - {shape: box, position_m: [0.64, 0.34, 0.355], size_m: [0.06, 0.06, 0.71]}
  - name: chair_1
    class: chair
    instance_id: 4
    position_m: [2.6, 5.4, 0]
    rpy_deg: [0, 0, 150]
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
    instance_id: 5
    position_m: [4.3, 2.5, 0.22]
    rpy_deg: [85, 0, 40]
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
    instance_id: 6
    position_m: [8, 2, 0]
    rpy_deg: [0, 0, 200]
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
    instance_id: 7
    position_m: [8.4, 0.9, 0]
    rpy_deg: [0, 0, 180]
    parts:
      - {shape: box, position_m: [0, 0, 0.2], size_m: [2, 1.4, 0.4]}
      - {shape: box, position_m: [0, 0, 0.5], size_m: [1.95, 1.35, 0.2]}
      - {shape: box, position_m: [-1.03, 0, 0.55], size_m: [0.06, 1.4, 1.1]}
      - {shape: box, position_m: [-0.7, 0, 0.65], size_m: [0.35, 1, 0.12]}
  - name: tv_1
    class: tv
    instance_id: 8
    position_m: [1.6, 0.35, 0]
    rpy_deg: [0, 0, 90]
    parts:
      - {shape: box, position_m: [0, 0, 0.25], size_m: [0.4, 1.4, 0.5]}
      - {shape: box, position_m: [0, 0, 0.85], size_m: [0.06, 1.2, 0.7]}
      - {shape: box, position_m: [0, 0, 0.52], size_m: [0.05, 0.08, 0.06]}
      - {shape: box, position_m: [0, 0, 0.505], size_m: [0.2, 0.35, 0.01]}
  - name: potted_plant_1
    class: "potted plant"
    instance_id: 9
    position_m: [0.5, 9.4, 0]
    parts:
      - {shape: cylinder, position_m: [0, 0, 0.15], radius_m: 0.15, length_m: 0.3}
      - {shape: cylinder, position_m: [0, 0, 0.45], radius_m: 0.02, length_m: 0.3}
      - {shape: sphere, position_m: [0, 0, 0.7], radius_m: 0.28}
      - {shape: sphere, position_m: [0.12, 0.1, 0.55], radius_m: 0.18}
# Privileged ground truth: the harness's metrics read it, the onboard side never does.
targets:
  - {class: person, instance_id: 1, position_m: [7.3, 7.4, 0.9], roi_margin_m: 0.8}
