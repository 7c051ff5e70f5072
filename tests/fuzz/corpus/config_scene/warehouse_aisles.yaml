# SIL scene 'warehouse_aisles' (written by make_scenes.py; see sim_hil/README.md).
# Own, harder: 24 x 16 x 4 m warehouse, six rows of loaded shelving; three people (target: the one behind the fifth row), a large teddy bear decoy, pallets and a forklift-like block.
name: warehouse_aisles
description: "Own, harder: 24 x 16 x 4 m warehouse, six rows of loaded shelving; three people (target: the one behind the fifth row), a large teddy bear decoy, pallets and a forklift-like block."
room: {size_m: [24, 16, 4], wall_thickness_m: 0.1, ceiling: true}
start: {position_m: [1.5, 1.5, 1.5], yaw_deg: 0}
objects:
  - name: shelf_1_1
    class: background
    instance_id: 0
    position_m: [4, 4.9, 0]
    parts:
      - {shape: box, position_m: [-0.43, -2.38, 1.5], size_m: [0.04, 0.04, 3]}
      - {shape: box, position_m: [-0.43, 2.38, 1.5], size_m: [0.04, 0.04, 3]}
      - {shape: box, position_m: [0.43, -2.38, 1.5], size_m: [0.04, 0.04, 3]}
      - {shape: box, position_m: [0.43, 2.38, 1.5], size_m: [0.04, 0.04, 3]}
      - {shape: box, position_m: [0, 0, 0.1], size_m: [0.9, 4.8, 0.03]}
      - {shape: box, position_m: [0.042, -2.118, 0.271], size_m: [0.78, 0.363, 0.312]}
      - {shape: box, position_m: [-0.032, -1.605, 0.274], size_m: [0.78, 0.377, 0.317]}
      - {shape: box, position_m: [-0.041, -1.061, 0.294], size_m: [0.78, 0.407, 0.359]}
      - {shape: box, position_m: [0.019, -0.61, 0.296], size_m: [0.78, 0.273, 0.362]}
      - {shape: box, position_m: [0.015, -0.167, 0.311], size_m: [0.78, 0.496, 0.393]}
      - {shape: box, position_m: [0.003, 0.398, 0.217], size_m: [0.78, 0.289, 0.203]}
      - {shape: box, position_m: [-0.047, 0.753, 0.239], size_m: [0.78, 0.298, 0.248]}
      - {shape: box, position_m: [0.002, 1.225, 0.299], size_m: [0.78, 0.36, 0.368]}
      - {shape: box, position_m: [-0.004, 1.771, 0.281], size_m: [0.78, 0.375, 0.332]}
      - {shape: box, position_m: [0, 0, 0.812], size_m: [0.9, 4.8, 0.03]}
      - {shape: box, position_m: [0.034, -2.05, 1.027], size_m: [0.78, 0.499, 0.399]}
      - {shape: box, position_m: [-0.021, -1.445, 0.95], size_m: [0.78, 0.329, 0.246]}
      - {shape: box, position_m: [0.035, -0.995, 0.968], size_m: [0.78, 0.442, 0.28]}
      - {shape: box, position_m: [-0.05, -0.403, 1.012], size_m: [0.78, 0.49, 0.369]}
      - {shape: box, position_m: [0.048, 0.173, 0.974], size_m: [0.78, 0.478, 0.294]}
      - {shape: box, position_m: [0.028, 0.675, 0.99], size_m: [0.78, 0.268, 0.326]}
      - {shape: box, position_m: [0.046, 1.049, 0.961], size_m: [0.78, 0.272, 0.267]}
      - {shape: box, position_m: [-0.04, 1.527, 0.952], size_m: [0.78, 0.279, 0.249]}
      - {shape: box, position_m: [0.006, 1.953, 0.945], size_m: [0.78, 0.449, 0.236]}
      - {shape: box, position_m: [0, 0, 1.525], size_m: [0.9, 4.8, 0.03]}
      - {shape: box, position_m: [-0.037, -2.151, 1.713], size_m: [0.78, 0.298, 0.346]}
      - {shape: box, position_m: [-0.029, -1.684, 1.682], size_m: [0.78, 0.279, 0.284]}
      - {shape: box, position_m: [-0.02, -1.194, 1.72], size_m: [0.78, 0.493, 0.361]}
      - {shape: box, position_m: [0.035, -0.569, 1.679], size_m: [0.78, 0.303, 0.279]}
      - {shape: box, position_m: [-0.029, -0.102, 1.739], size_m: [0.78, 0.275, 0.398]}
      - {shape: box, position_m: [-0.02, 0.359, 1.673], size_m: [0.78, 0.443, 0.266]}
      - {shape: box, position_m: [-0.026, 0.781, 1.698], size_m: [0.78, 0.273, 0.317]}
      - {shape: box, position_m: [0.046, 1.259, 1.685], size_m: [0.78, 0.343, 0.291]}
      - {shape: box, position_m: [-0.032, 1.774, 1.727], size_m: [0.78, 0.394, 0.373]}
      - {shape: box, position_m: [0, 0, 2.238], size_m: [0.9, 4.8, 0.03]}
      - {shape: box, position_m: [-0.025, -2.061, 2.434], size_m: [0.78, 0.477, 0.364]}
      - {shape: box, position_m: [-0.03, -1.518, 2.447], size_m: [0.78, 0.435, 0.388]}
      - {shape: box, position_m: [-0.008, -0.825, 2.413], size_m: [0.78, 0.471, 0.321]}
      - {shape: box, position_m: [-0.026, -0.389, 2.449], size_m: [0.78, 0.26, 0.393]}
      - {shape: box, position_m: [0.01, 0.089, 2.435], size_m: [0.78, 0.314, 0.365]}
      - {shape: box, position_m: [-0.043, 0.502, 2.425], size_m: [0.78, 0.294, 0.344]}
      - {shape: box, position_m: [0.011, 0.939, 2.438], size_m: [0.78, 0.39, 0.37]}
      - {shape: box, position_m: [-0.048, 1.48, 2.373], size_m: [0.78, 0.479, 0.241]}
      - {shape: box, position_m: [-0.032, 2.004, 2.359], size_m: [0.78, 0.361, 0.212]}
      - {shape: box, position_m: [0, 0, 2.95], size_m: [0.9, 4.8, 0.03]}
  - name: shelf_1_2
    class: background
    instance_id: 0
    position_m: [4, 11.6, 0]
    parts:
      - {shape: box, position_m: [-0.43, -2.38, 1.5], size_m: [0.04, 0.04, 3]}
      - {shape: box, position_m: [-0.43, 2.38, 1.5], size_m: [0.04, 0.04, 3]}
      - {shape: box, position_m: [0.43, -2.38, 1.5], size_m: [0.04, 0.04, 3]}
      - {shape: box, position_m: [0.43, 2.38, 1.5], size_m: [0.04, 0.04, 3]}
      - {shape: box, position_m: [0, 0, 0.1], size_m: [0.9, 4.8, 0.03]}
      - {shape: box, position_m: [-0.014, -2.103, 0.228], size_m: [0.78, 0.393, 0.226]}
      - {shape: box, position_m: [0.019, -1.431, 0.281], size_m: [0.78, 0.495, 0.331]}
      - {shape: box, position_m: [-0.048, -0.874, 0.219], size_m: [0.78, 0.285, 0.207]}
      - {shape: box, position_m: [-0.048, -0.287, 0.311], size_m: [0.78, 0.425, 0.393]}
      - {shape: box, position_m: [-0.018, 0.288, 0.288], size_m: [0.78, 0.371, 0.346]}
      - {shape: box, position_m: [0.024, 0.858, 0.27], size_m: [0.78, 0.269, 0.309]}
      - {shape: box, position_m: [0.029, 1.439, 0.285], size_m: [0.78, 0.434, 0.341]}
      - {shape: box, position_m: [0.04, 2.058, 0.284], size_m: [0.78, 0.338, 0.337]}
      - {shape: box, position_m: [0, 0, 0.812], size_m: [0.9, 4.8, 0.03]}
      - {shape: box, position_m: [0.036, -2.123, 1.007], size_m: [0.78, 0.354, 0.358]}
      - {shape: box, position_m: [0.008, -1.578, 0.966], size_m: [0.78, 0.406, 0.276]}
      - {shape: box, position_m: [0.049, -1.068, 0.991], size_m: [0.78, 0.27, 0.328]}
      - {shape: box, position_m: [0.024, -0.491, 0.966], size_m: [0.78, 0.432, 0.278]}
      - {shape: box, position_m: [-0.042, 0.071, 1.011], size_m: [0.78, 0.36, 0.368]}
      - {shape: box, position_m: [-0.002, 0.58, 0.988], size_m: [0.78, 0.257, 0.32]}
      - {shape: box, position_m: [0.011, 1.017, 0.977], size_m: [0.78, 0.425, 0.299]}
      - {shape: box, position_m: [-0.02, 1.62, 0.929], size_m: [0.78, 0.314, 0.202]}
      - {shape: box, position_m: [0.041, 2.113, 0.944], size_m: [0.78, 0.301, 0.234]}
      - {shape: box, position_m: [0, 0, 1.525], size_m: [0.9, 4.8, 0.03]}
      - {shape: box, position_m: [-0.017, -2.12, 1.729], size_m: [0.78, 0.36, 0.378]}
      - {shape: box, position_m: [0.031, -1.607, 1.683], size_m: [0.78, 0.3, 0.286]}
      - {shape: box, position_m: [0.008, -0.989, 1.678], size_m: [0.78, 0.47, 0.277]}
      - {shape: box, position_m: [0.034, -0.498, 1.69], size_m: [0.78, 0.284, 0.299]}
      - {shape: box, position_m: [-0.022, 0.077, 1.735], size_m: [0.78, 0.428, 0.39]}
      - {shape: box, position_m: [-0.029, 0.556, 1.668], size_m: [0.78, 0.363, 0.255]}
      - {shape: box, position_m: [-0.018, 1.074, 1.689], size_m: [0.78, 0.406, 0.299]}
      - {shape: box, position_m: [-0.043, 1.742, 1.685], size_m: [0.78, 0.496, 0.29]}
      - {shape: box, position_m: [0, 0, 2.238], size_m: [0.9, 4.8, 0.03]}
      - {shape: box, position_m: [0.021, -2.066, 2.357], size_m: [0.78, 0.468, 0.208]}
      - {shape: box, position_m: [-0.048, -1.504, 2.432], size_m: [0.78, 0.327, 0.358]}
      - {shape: box, position_m: [0.033, -1.081, 2.355], size_m: [0.78, 0.364, 0.205]}
      - {shape: box, position_m: [0.013, -0.659, 2.357], size_m: [0.78, 0.285, 0.209]}
      - {shape: box, position_m: [0.031, -0.174, 2.418], size_m: [0.78, 0.407, 0.331]}
      - {shape: box, position_m: [-0.002, 0.482, 2.372], size_m: [0.78, 0.421, 0.24]}
      - {shape: box, position_m: [0.021, 0.905, 2.4], size_m: [0.78, 0.253, 0.294]}
      - {shape: box, position_m: [0.02, 1.276, 2.387], size_m: [0.78, 0.318, 0.269]}
      - {shape: box, position_m: [-0.011, 1.791, 2.428], size_m: [0.78, 0.404, 0.351]}
      - {shape: box, position_m: [0, 0, 2.95], size_m: [0.9, 4.8, 0.03]}
  - name: shelf_2_1
    class: background
    instance_id: 0
    position_m: [7, 4.9, 0]
    parts:
      - {shape: box, position_m: [-0.43, -2.38, 1.5], size_m: [0.04, 0.04, 3]}
      - {shape: box, position_m: [-0.43, 2.38, 1.5], size_m: [0.04, 0.04, 3]}
      - {shape: box, position_m: [0.43, -2.38, 1.5], size_m: [0.04, 0.04, 3]}
      - {shape: box, position_m: [0.43, 2.38, 1.5], size_m: [0.04, 0.04, 3]}
      - {shape: box, position_m: [0, 0, 0.1], size_m: [0.9, 4.8, 0.03]}
      - {shape: box, position_m: [0.043, -2.062, 0.224], size_m: [0.78, 0.477, 0.217]}
      - {shape: box, position_m: [0.013, -1.488, 0.26], size_m: [0.78, 0.282, 0.291]}
      - {shape: box, position_m: [0.038, -0.942, 0.272], size_m: [0.78, 0.344, 0.314]}
      - {shape: box, position_m: [0.015, -0.318, 0.261], size_m: [0.78, 0.486, 0.293]}
      - {shape: box, position_m: [0.014, 0.231, 0.297], size_m: [0.78, 0.43, 0.364]}
      - {shape: box, position_m: [0.048, 0.792, 0.305], size_m: [0.78, 0.303, 0.38]}
      - {shape: box, position_m: [-0.018, 1.381, 0.294], size_m: [0.78, 0.384, 0.358]}
      - {shape: box, position_m: [-0.042, 2.037, 0.25], size_m: [0.78, 0.464, 0.27]}
      - {shape: box, position_m: [0, 0, 0.812], size_m: [0.9, 4.8, 0.03]}
      - {shape: box, position_m: [-0.001, -2.106, 1.004], size_m: [0.78, 0.388, 0.354]}
      - {shape: box, position_m: [0.03, -1.631, 0.934], size_m: [0.78, 0.452, 0.213]}
      - {shape: box, position_m: [-0.036, -1.153, 1.006], size_m: [0.78, 0.334, 0.358]}
      - {shape: box, position_m: [0.034, -0.717, 1], size_m: [0.78, 0.379, 0.345]}
      - {shape: box, position_m: [0.045, -0.096, 0.977], size_m: [0.78, 0.486, 0.299]}
      - {shape: box, position_m: [-0.021, 0.367, 0.98], size_m: [0.78, 0.305, 0.305]}
      - {shape: box, position_m: [0.034, 0.92, 0.98], size_m: [0.78, 0.41, 0.305]}
      - {shape: box, position_m: [0.035, 1.451, 0.966], size_m: [0.78, 0.328, 0.276]}
      - {shape: box, position_m: [0.047, 1.996, 1.013], size_m: [0.78, 0.302, 0.37]}
      - {shape: box, position_m: [0, 0, 1.525], size_m: [0.9, 4.8, 0.03]}
      - {shape: box, position_m: [0.004, -2.103, 1.66], size_m: [0.78, 0.393, 0.24]}
      - {shape: box, position_m: [0.047, -1.555, 1.643], size_m: [0.78, 0.401, 0.206]}
      - {shape: box, position_m: [0.006, -1.027, 1.72], size_m: [0.78, 0.35, 0.36]}
      - {shape: box, position_m: [0.004, -0.492, 1.647], size_m: [0.78, 0.423, 0.213]}
      - {shape: box, position_m: [-0.023, 0.097, 1.732], size_m: [0.78, 0.489, 0.385]}
      - {shape: box, position_m: [0.032, 0.627, 1.683], size_m: [0.78, 0.282, 0.287]}
      - {shape: box, position_m: [-0.031, 1.183, 1.672], size_m: [0.78, 0.369, 0.263]}
      - {shape: box, position_m: [0.028, 1.781, 1.653], size_m: [0.78, 0.481, 0.226]}
      - {shape: box, position_m: [0, 0, 2.238], size_m: [0.9, 4.8, 0.03]}
      - {shape: box, position_m: [0.019, -2.151, 2.375], size_m: [0.78, 0.299, 0.245]}
      - {shape: box, position_m: [-0.04, -1.718, 2.414], size_m: [0.78, 0.339, 0.324]}
      - {shape: box, position_m: [-0.025, -1.212, 2.404], size_m: [0.78, 0.281, 0.302]}
      - {shape: box, position_m: [-0.012, -0.791, 2.396], size_m: [0.78, 0.383, 0.287]}
      - {shape: box, position_m: [-0.03, -0.275, 2.368], size_m: [0.78, 0.382, 0.232]}
      - {shape: box, position_m: [0.035, 0.297, 2.405], size_m: [0.78, 0.41, 0.306]}
      - {shape: box, position_m: [0.024, 0.906, 2.376], size_m: [0.78, 0.464, 0.247]}
      - {shape: box, position_m: [-0.019, 1.588, 2.384], size_m: [0.78, 0.476, 0.263]}
      - {shape: box, position_m: [0, 0, 2.95], size_m: [0.9, 4.8, 0.03]}
  - name: shelf_2_2
    class: background
    instance_id: 0
    position_m: [7, 11.6, 0]
    parts:
      - {shape: box, position_m: [-0.43, -2.38, 1.5], size_m: [0.04, 0.04, 3]}
      - {shape: box, position_m: [-0.43, 2.38, 1.5], size_m: [0.04, 0.04, 3]}
      - {shape: box, position_m: [0.43, -2.38, 1.5], size_m: [0.04, 0.04, 3]}
      - {shape: box, position_m: [0.43, 2.38, 1.5], size_m: [0.04, 0.04, 3]}
      - {shape: box, position_m: [0, 0, 0.1], size_m: [0.9, 4.8, 0.03]}
      - {shape: box, position_m: [0.039, -2.148, 0.315], size_m: [0.78, 0.305, 0.4]}
      - {shape: box, position_m: [-0.024, -1.764, 0.288], size_m: [0.78, 0.31, 0.345]}
      - {shape: box, position_m: [0.029, -1.31, 0.257], size_m: [0.78, 0.458, 0.284]}
      - {shape: box, position_m: [-0.048, -0.831, 0.284], size_m: [0.78, 0.351, 0.337]}
      - {shape: box, position_m: [0.047, -0.355, 0.306], size_m: [0.78, 0.421, 0.382]}
      - {shape: box, position_m: [0, 0.117, 0.291], size_m: [0.78, 0.376, 0.352]}
      - {shape: box, position_m: [-0.039, 0.641, 0.222], size_m: [0.78, 0.297, 0.214]}
      - {shape: box, position_m: [0.007, 1.041, 0.266], size_m: [0.78, 0.388, 0.303]}
      - {shape: box, position_m: [0.034, 1.462, 0.235], size_m: [0.78, 0.296, 0.241]}
      - {shape: box, position_m: [-0.044, 2.099, 0.225], size_m: [0.78, 0.482, 0.219]}
      - {shape: box, position_m: [0, 0, 0.812], size_m: [0.9, 4.8, 0.03]}
      - {shape: box, position_m: [-0.017, -2.117, 1.004], size_m: [0.78, 0.366, 0.353]}
      - {shape: box, position_m: [0.01, -1.602, 0.971], size_m: [0.78, 0.379, 0.286]}
      - {shape: box, position_m: [-0.032, -1.147, 1.012], size_m: [0.78, 0.425, 0.369]}
      - {shape: box, position_m: [-0.03, -0.576, 0.968], size_m: [0.78, 0.435, 0.281]}
      - {shape: box, position_m: [0.039, -0.087, 0.929], size_m: [0.78, 0.378, 0.203]}
      - {shape: box, position_m: [0.013, 0.526, 1.014], size_m: [0.78, 0.426, 0.372]}
      - {shape: box, position_m: [0.048, 1.07, 0.978], size_m: [0.78, 0.4, 0.301]}
      - {shape: box, position_m: [0.024, 1.638, 1.019], size_m: [0.78, 0.315, 0.382]}
      - {shape: box, position_m: [0, 0, 1.525], size_m: [0.9, 4.8, 0.03]}
      - {shape: box, position_m: [0.04, -2.073, 1.681], size_m: [0.78, 0.454, 0.281]}
      - {shape: box, position_m: [0.027, -1.409, 1.717], size_m: [0.78, 0.424, 0.353]}
      - {shape: box, position_m: [-0.016, -0.85, 1.647], size_m: [0.78, 0.431, 0.214]}
      - {shape: box, position_m: [0.014, -0.365, 1.676], size_m: [0.78, 0.253, 0.271]}
      - {shape: box, position_m: [0.017, 0.09, 1.734], size_m: [0.78, 0.308, 0.389]}
      - {shape: box, position_m: [0.003, 0.569, 1.697], size_m: [0.78, 0.415, 0.314]}
      - {shape: box, position_m: [0.02, 1.155, 1.704], size_m: [0.78, 0.5, 0.328]}
      - {shape: box, position_m: [0.012, 1.855, 1.642], size_m: [0.78, 0.495, 0.205]}
      - {shape: box, position_m: [0, 0, 2.238], size_m: [0.9, 4.8, 0.03]}
      - {shape: box, position_m: [-0.045, -2.143, 2.393], size_m: [0.78, 0.314, 0.28]}
      - {shape: box, position_m: [-0.025, -1.725, 2.362], size_m: [0.78, 0.344, 0.22]}
      - {shape: box, position_m: [0.047, -1.128, 2.403], size_m: [0.78, 0.388, 0.302]}
      - {shape: box, position_m: [0.031, -0.521, 2.416], size_m: [0.78, 0.499, 0.328]}
      - {shape: box, position_m: [-0.045, -0.007, 2.428], size_m: [0.78, 0.399, 0.352]}
      - {shape: box, position_m: [-0.033, 0.574, 2.4], size_m: [0.78, 0.29, 0.294]}
      - {shape: box, position_m: [0.045, 1.069, 2.358], size_m: [0.78, 0.403, 0.212]}
      - {shape: box, position_m: [-0.013, 1.596, 2.412], size_m: [0.78, 0.382, 0.32]}
      - {shape: box, position_m: [-0.022, 2.101, 2.409], size_m: [0.78, 0.414, 0.312]}
      - {shape: box, position_m: [0, 0, 2.95], size_m: [0.9, 4.8, 0.03]}
  - name: shelf_3_1
    class: background
    instance_id: 0
    position_m: [10, 4.9, 0]
    parts:
      - {shape: box, position_m: [-0.43, -2.38, 1.5], size_m: [0.04, 0.04, 3]}
      - {shape: box, position_m: [-0.43, 2.38, 1.5], size_m: [0.04, 0.04, 3]}
      - {shape: box, position_m: [0.43, -2.38, 1.5], size_m: [0.04, 0.04, 3]}
      - {shape: box, position_m: [0.43, 2.38, 1.5], size_m: [0.04, 0.04, 3]}
      - {shape: box, position_m: [0, 0, 0.1], size_m: [0.9, 4.8, 0.03]}
      - {shape: box, position_m: [-0.025, -2.138, 0.216], size_m: [0.78, 0.324, 0.203]}
      - {shape: box, position_m: [-0.011, -1.773, 0.29], size_m: [0.78, 0.289, 0.351]}
      - {shape: box, position_m: [0.049, -1.18, 0.22], size_m: [0.78, 0.437, 0.21]}
      - {shape: box, position_m: [-0.007, -0.589, 0.306], size_m: [0.78, 0.268, 0.381]}
      - {shape: box, position_m: [0.002, -0.062, 0.239], size_m: [0.78, 0.493, 0.249]}
      - {shape: box, position_m: [0.048, 0.637, 0.262], size_m: [0.78, 0.431, 0.294]}
      - {shape: box, position_m: [0.012, 1.266, 0.227], size_m: [0.78, 0.401, 0.223]}
      - {shape: box, position_m: [0.003, 1.758, 0.22], size_m: [0.78, 0.301, 0.21]}
      - {shape: box, position_m: [-0.004, 2.164, 0.282], size_m: [0.78, 0.361, 0.334]}
      - {shape: box, position_m: [0, 0, 0.812], size_m: [0.9, 4.8, 0.03]}
      - {shape: box, position_m: [0.028, -2.102, 0.969], size_m: [0.78, 0.396, 0.284]}
      - {shape: box, position_m: [0.023, -1.499, 1.023], size_m: [0.78, 0.499, 0.391]}
      - {shape: box, position_m: [0.028, -1.012, 1.017], size_m: [0.78, 0.278, 0.379]}
      - {shape: box, position_m: [0.019, -0.528, 0.955], size_m: [0.78, 0.34, 0.254]}
      - {shape: box, position_m: [0.025, 0.004, 0.991], size_m: [0.78, 0.398, 0.327]}
      - {shape: box, position_m: [0.042, 0.447, 1.025], size_m: [0.78, 0.312, 0.396]}
      - {shape: box, position_m: [-0.023, 0.959, 0.934], size_m: [0.78, 0.26, 0.212]}
      - {shape: box, position_m: [0.004, 1.427, 0.938], size_m: [0.78, 0.406, 0.22]}
      - {shape: box, position_m: [0.005, 1.83, 0.995], size_m: [0.78, 0.272, 0.335]}
      - {shape: box, position_m: [0, 0, 1.525], size_m: [0.9, 4.8, 0.03]}
      - {shape: box, position_m: [-0.029, -2.128, 1.688], size_m: [0.78, 0.343, 0.296]}
      - {shape: box, position_m: [-0.043, -1.62, 1.724], size_m: [0.78, 0.436, 0.368]}
      - {shape: box, position_m: [0.027, -1.102, 1.702], size_m: [0.78, 0.452, 0.325]}
      - {shape: box, position_m: [0.031, -0.605, 1.666], size_m: [0.78, 0.356, 0.252]}
      - {shape: box, position_m: [-0.017, -0.096, 1.739], size_m: [0.78, 0.413, 0.398]}
      - {shape: box, position_m: [-0.007, 0.488, 1.732], size_m: [0.78, 0.437, 0.384]}
      - {shape: box, position_m: [-0.042, 0.968, 1.728], size_m: [0.78, 0.274, 0.375]}
      - {shape: box, position_m: [0.019, 1.367, 1.688], size_m: [0.78, 0.391, 0.297]}
      - {shape: box, position_m: [-0.029, 1.894, 1.648], size_m: [0.78, 0.444, 0.215]}
      - {shape: box, position_m: [0, 0, 2.238], size_m: [0.9, 4.8, 0.03]}
      - {shape: box, position_m: [0.022, -2.165, 2.383], size_m: [0.78, 0.27, 0.261]}
      - {shape: box, position_m: [-0.014, -1.68, 2.367], size_m: [0.78, 0.321, 0.229]}
      - {shape: box, position_m: [0.021, -1.154, 2.364], size_m: [0.78, 0.342, 0.223]}
      - {shape: box, position_m: [0.041, -0.58, 2.446], size_m: [0.78, 0.48, 0.388]}
      - {shape: box, position_m: [-0.018, 0.023, 2.383], size_m: [0.78, 0.451, 0.261]}
      - {shape: box, position_m: [-0.025, 0.62, 2.442], size_m: [0.78, 0.484, 0.379]}
      - {shape: box, position_m: [-0.01, 1.155, 2.389], size_m: [0.78, 0.341, 0.273]}
      - {shape: box, position_m: [0.03, 1.603, 2.409], size_m: [0.78, 0.299, 0.313]}
      - {shape: box, position_m: [-0.032, 2.14, 2.409], size_m: [0.78, 0.459, 0.313]}
      - {shape: box, position_m: [0, 0, 2.95], size_m: [0.9, 4.8, 0.03]}
  - name: shelf_3_2
    class: background
    instance_id: 0
    position_m: [10, 11.6, 0]
    parts:
      - {shape: box, position_m: [-0.43, -2.38, 1.5], size_m: [0.04, 0.04, 3]}
      - {shape: box, position_m: [-0.43, 2.38, 1.5], size_m: [0.04, 0.04, 3]}
      - {shape: box, position_m: [0.43, -2.38, 1.5], size_m: [0.04, 0.04, 3]}
      - {shape: box, position_m: [0.43, 2.38, 1.5], size_m: [0.04, 0.04, 3]}
      - {shape: box, position_m: [0, 0, 0.1], size_m: [0.9, 4.8, 0.03]}
      - {shape: box, position_m: [-0.048, -2.065, 0.243], size_m: [0.78, 0.47, 0.256]}
      - {shape: box, position_m: [0.047, -1.484, 0.272], size_m: [0.78, 0.386, 0.313]}
      - {shape: box, position_m: [0.005, -0.885, 0.221], size_m: [0.78, 0.451, 0.213]}
      - {shape: box, position_m: [0.024, -0.316, 0.223], size_m: [0.78, 0.271, 0.216]}
      - {shape: box, position_m: [-0.036, 0.185, 0.278], size_m: [0.78, 0.271, 0.327]}
      - {shape: box, position_m: [-0.028, 0.726, 0.24], size_m: [0.78, 0.412, 0.249]}
      - {shape: box, position_m: [-0.011, 1.325, 0.291], size_m: [0.78, 0.38, 0.353]}
      - {shape: box, position_m: [-0.001, 1.879, 0.282], size_m: [0.78, 0.492, 0.334]}
      - {shape: box, position_m: [0, 0, 0.812], size_m: [0.9, 4.8, 0.03]}
      - {shape: box, position_m: [0.041, -2.085, 0.998], size_m: [0.78, 0.43, 0.342]}
      - {shape: box, position_m: [0.035, -1.509, 0.994], size_m: [0.78, 0.457, 0.333]}
      - {shape: box, position_m: [0.046, -0.841, 1.016], size_m: [0.78, 0.458, 0.378]}
      - {shape: box, position_m: [0.03, -0.243, 0.999], size_m: [0.78, 0.381, 0.342]}
      - {shape: box, position_m: [0.024, 0.259, 0.942], size_m: [0.78, 0.355, 0.229]}
      - {shape: box, position_m: [-0.03, 0.857, 0.944], size_m: [0.78, 0.344, 0.234]}
      - {shape: box, position_m: [-0.044, 1.326, 1.024], size_m: [0.78, 0.323, 0.394]}
      - {shape: box, position_m: [0.028, 1.738, 0.992], size_m: [0.78, 0.279, 0.33]}
      - {shape: box, position_m: [0.008, 2.096, 0.973], size_m: [0.78, 0.266, 0.292]}
      - {shape: box, position_m: [0, 0, 1.525], size_m: [0.9, 4.8, 0.03]}
      - {shape: box, position_m: [-0.032, -2.17, 1.651], size_m: [0.78, 0.259, 0.222]}
      - {shape: box, position_m: [0.009, -1.793, 1.712], size_m: [0.78, 0.309, 0.343]}
      - {shape: box, position_m: [-0.033, -1.396, 1.668], size_m: [0.78, 0.296, 0.256]}
      - {shape: box, position_m: [0.032, -0.882, 1.695], size_m: [0.78, 0.328, 0.31]}
      - {shape: box, position_m: [0.041, -0.415, 1.729], size_m: [0.78, 0.315, 0.377]}
      - {shape: box, position_m: [-0.002, 0.055, 1.736], size_m: [0.78, 0.387, 0.391]}
      - {shape: box, position_m: [0.03, 0.474, 1.735], size_m: [0.78, 0.262, 0.39]}
      - {shape: box, position_m: [-0.023, 0.923, 1.692], size_m: [0.78, 0.382, 0.303]}
      - {shape: box, position_m: [-0.049, 1.569, 1.664], size_m: [0.78, 0.414, 0.248]}
      - {shape: box, position_m: [0.021, 2.092, 1.72], size_m: [0.78, 0.343, 0.359]}
      - {shape: box, position_m: [0, 0, 2.238], size_m: [0.9, 4.8, 0.03]}
      - {shape: box, position_m: [-0.018, -2.155, 2.368], size_m: [0.78, 0.289, 0.231]}
      - {shape: box, position_m: [0.014, -1.675, 2.404], size_m: [0.78, 0.467, 0.303]}
      - {shape: box, position_m: [-0.035, -1.035, 2.406], size_m: [0.78, 0.317, 0.307]}
      - {shape: box, position_m: [0.035, -0.547, 2.435], size_m: [0.78, 0.25, 0.364]}
      - {shape: box, position_m: [0.022, -0.072, 2.379], size_m: [0.78, 0.271, 0.254]}
      - {shape: box, position_m: [0.046, 0.318, 2.399], size_m: [0.78, 0.37, 0.294]}
      - {shape: box, position_m: [0.029, 0.902, 2.383], size_m: [0.78, 0.464, 0.261]}
      - {shape: box, position_m: [0.033, 1.507, 2.362], size_m: [0.78, 0.479, 0.218]}
      - {shape: box, position_m: [-0.034, 2.032, 2.405], size_m: [0.78, 0.386, 0.305]}
      - {shape: box, position_m: [0, 0, 2.95], size_m: [0.9, 4.8, 0.03]}
  - name: shelf_4_1
    class: background
    instance_id: 0
    position_m: [13, 4.9, 0]
    parts:
      - {shape: box, position_m: [-0.43, -2.38, 1.5], size_m: [0.04, 0.04, 3]}
      - {shape: box, position_m: [-0.43, 2.38, 1.5], size_m: [0.04, 0.04, 3]}
      - {shape: box, position_m: [0.43, -2.38, 1.5], size_m: [0.04, 0.04, 3]}
      - {shape: box, position_m: [0.43, 2.38, 1.5], size_m: [0.04, 0.04, 3]}
      - {shape: box, position_m: [0, 0, 0.1], size_m: [0.9, 4.8, 0.03]}
      - {shape: box, position_m: [-0.042, -2.136, 0.246], size_m: [0.78, 0.328, 0.262]}
      - {shape: box, position_m: [-0.014, -1.678, 0.287], size_m: [0.78, 0.367, 0.343]}
      - {shape: box, position_m: [-0.004, -1.169, 0.254], size_m: [0.78, 0.276, 0.279]}
      - {shape: box, position_m: [-0.049, -0.558, 0.28], size_m: [0.78, 0.457, 0.331]}
      - {shape: box, position_m: [0.006, 0.01, 0.239], size_m: [0.78, 0.428, 0.247]}
      - {shape: box, position_m: [0.03, 0.491, 0.314], size_m: [0.78, 0.253, 0.398]}
      - {shape: box, position_m: [-0.012, 0.911, 0.244], size_m: [0.78, 0.404, 0.258]}
      - {shape: box, position_m: [-0.011, 1.433, 0.249], size_m: [0.78, 0.325, 0.267]}
      - {shape: box, position_m: [0.023, 1.936, 0.235], size_m: [0.78, 0.314, 0.24]}
      - {shape: box, position_m: [0, 0, 0.812], size_m: [0.9, 4.8, 0.03]}
      - {shape: box, position_m: [0.022, -2.057, 0.984], size_m: [0.78, 0.486, 0.313]}
      - {shape: box, position_m: [-0.036, -1.469, 0.937], size_m: [0.78, 0.457, 0.218]}
      - {shape: box, position_m: [-0.032, -0.962, 0.998], size_m: [0.78, 0.419, 0.342]}
      - {shape: box, position_m: [-0.041, -0.392, 0.987], size_m: [0.78, 0.459, 0.319]}
      - {shape: box, position_m: [-0.009, 0.077, 0.94], size_m: [0.78, 0.289, 0.225]}
      - {shape: box, position_m: [0.001, 0.527, 0.97], size_m: [0.78, 0.48, 0.285]}
      - {shape: box, position_m: [-0.011, 1.167, 1.01], size_m: [0.78, 0.442, 0.364]}
      - {shape: box, position_m: [-0.01, 1.681, 0.929], size_m: [0.78, 0.353, 0.203]}
      - {shape: box, position_m: [0, 0, 1.525], size_m: [0.9, 4.8, 0.03]}
      - {shape: box, position_m: [0.016, -2.052, 1.719], size_m: [0.78, 0.495, 0.358]}
      - {shape: box, position_m: [-0.016, -1.505, 1.673], size_m: [0.78, 0.255, 0.266]}
      - {shape: box, position_m: [0.001, -1.06, 1.678], size_m: [0.78, 0.277, 0.276]}
      - {shape: box, position_m: [-0.034, -0.486, 1.701], size_m: [0.78, 0.456, 0.322]}
      - {shape: box, position_m: [-0.015, 0.184, 1.695], size_m: [0.78, 0.476, 0.31]}
      - {shape: box, position_m: [0.049, 0.714, 1.711], size_m: [0.78, 0.285, 0.343]}
      - {shape: box, position_m: [-0.03, 1.225, 1.724], size_m: [0.78, 0.429, 0.367]}
      - {shape: box, position_m: [-0.042, 1.882, 1.66], size_m: [0.78, 0.407, 0.24]}
      - {shape: box, position_m: [0, 0, 2.238], size_m: [0.9, 4.8, 0.03]}
      - {shape: box, position_m: [-0.017, -2.103, 2.422], size_m: [0.78, 0.394, 0.339]}
      - {shape: box, position_m: [-0.038, -1.5, 2.399], size_m: [0.78, 0.34, 0.293]}
      - {shape: box, position_m: [0.004, -0.943, 2.443], size_m: [0.78, 0.284, 0.381]}
      - {shape: box, position_m: [0.041, -0.444, 2.379], size_m: [0.78, 0.39, 0.253]}
      - {shape: box, position_m: [-0.038, 0.227, 2.413], size_m: [0.78, 0.454, 0.32]}
      - {shape: box, position_m: [-0.026, 0.83, 2.442], size_m: [0.78, 0.322, 0.379]}
      - {shape: box, position_m: [0.005, 1.385, 2.371], size_m: [0.78, 0.458, 0.237]}
      - {shape: box, position_m: [0.049, 1.808, 2.371], size_m: [0.78, 0.258, 0.236]}
      - {shape: box, position_m: [0, 0, 2.95], size_m: [0.9, 4.8, 0.03]}
  - name: shelf_4_2
    class: background
    instance_id: 0
    position_m: [13, 11.6, 0]
    parts:
      - {shape: box, position_m: [-0.43, -2.38, 1.5], size_m: [0.04, 0.04, 3]}
      - {shape: box, position_m: [-0.43, 2.38, 1.5], size_m: [0.04, 0.04, 3]}
      - {shape: box, position_m: [0.43, -2.38, 1.5], size_m: [0.04, 0.04, 3]}
      - {shape: box, position_m: [0.43, 2.38, 1.5], size_m: [0.04, 0.04, 3]}
      - {shape: box, position_m: [0, 0, 0.1], size_m: [0.9, 4.8, 0.03]}
      - {shape: box, position_m: [0.017, -2.093, 0.246], size_m: [0.78, 0.415, 0.262]}
      - {shape: box, position_m: [0.03, -1.515, 0.274], size_m: [0.78, 0.345, 0.318]}
      - {shape: box, position_m: [-0.036, -1.139, 0.262], size_m: [0.78, 0.3, 0.294]}
      - {shape: box, position_m: [0.002, -0.666, 0.232], size_m: [0.78, 0.392, 0.235]}
      - {shape: box, position_m: [0.014, -0.171, 0.248], size_m: [0.78, 0.392, 0.266]}
      - {shape: box, position_m: [0.046, 0.292, 0.229], size_m: [0.78, 0.418, 0.229]}
      - {shape: box, position_m: [0.012, 0.854, 0.256], size_m: [0.78, 0.367, 0.282]}
      - {shape: box, position_m: [-0.001, 1.446, 0.29], size_m: [0.78, 0.44, 0.35]}
      - {shape: box, position_m: [-0.009, 2.144, 0.301], size_m: [0.78, 0.46, 0.371]}
      - {shape: box, position_m: [0, 0, 0.812], size_m: [0.9, 4.8, 0.03]}
      - {shape: box, position_m: [0.003, -2.104, 1.018], size_m: [0.78, 0.391, 0.381]}
      - {shape: box, position_m: [-0.018, -1.574, 1.018], size_m: [0.78, 0.358, 0.381]}
      - {shape: box, position_m: [0.023, -1.119, 1.018], size_m: [0.78, 0.431, 0.38]}
      - {shape: box, position_m: [0.009, -0.515, 0.958], size_m: [0.78, 0.438, 0.261]}
      - {shape: box, position_m: [0, -0.091, 0.972], size_m: [0.78, 0.281, 0.289]}
      - {shape: box, position_m: [0.003, 0.31, 0.997], size_m: [0.78, 0.263, 0.339]}
      - {shape: box, position_m: [-0.026, 0.703, 0.967], size_m: [0.78, 0.327, 0.279]}
      - {shape: box, position_m: [0.017, 1.169, 1.024], size_m: [0.78, 0.478, 0.393]}
      - {shape: box, position_m: [-0.028, 1.809, 1.008], size_m: [0.78, 0.355, 0.361]}
      - {shape: box, position_m: [0, 0, 1.525], size_m: [0.9, 4.8, 0.03]}
      - {shape: box, position_m: [-0.04, -2.104, 1.73], size_m: [0.78, 0.392, 0.381]}
      - {shape: box, position_m: [0.045, -1.559, 1.694], size_m: [0.78, 0.281, 0.308]}
      - {shape: box, position_m: [-0.018, -1.213, 1.67], size_m: [0.78, 0.311, 0.26]}
      - {shape: box, position_m: [-0.01, -0.758, 1.722], size_m: [0.78, 0.474, 0.363]}
      - {shape: box, position_m: [-0.047, -0.202, 1.645], size_m: [0.78, 0.396, 0.209]}
      - {shape: box, position_m: [0.043, 0.389, 1.69], size_m: [0.78, 0.327, 0.3]}
      - {shape: box, position_m: [-0.02, 0.982, 1.661], size_m: [0.78, 0.368, 0.241]}
      - {shape: box, position_m: [0.034, 1.638, 1.66], size_m: [0.78, 0.474, 0.239]}
      - {shape: box, position_m: [0.038, 2.18, 1.657], size_m: [0.78, 0.368, 0.234]}
      - {shape: box, position_m: [0, 0, 2.238], size_m: [0.9, 4.8, 0.03]}
      - {shape: box, position_m: [-0.031, -2.15, 2.416], size_m: [0.78, 0.301, 0.326]}
      - {shape: box, position_m: [0.023, -1.642, 2.363], size_m: [0.78, 0.263, 0.221]}
      - {shape: box, position_m: [0.021, -1.161, 2.439], size_m: [0.78, 0.475, 0.374]}
      - {shape: box, position_m: [-0.005, -0.634, 2.446], size_m: [0.78, 0.424, 0.388]}
      - {shape: box, position_m: [0.021, -0.204, 2.383], size_m: [0.78, 0.306, 0.261]}
      - {shape: box, position_m: [0.016, 0.186, 2.376], size_m: [0.78, 0.295, 0.247]}
      - {shape: box, position_m: [0.038, 0.713, 2.419], size_m: [0.78, 0.343, 0.332]}
      - {shape: box, position_m: [0.043, 1.207, 2.383], size_m: [0.78, 0.307, 0.26]}
      - {shape: box, position_m: [-0.041, 1.703, 2.416], size_m: [0.78, 0.319, 0.328]}
      - {shape: box, position_m: [0, 0, 2.95], size_m: [0.9, 4.8, 0.03]}
  - name: shelf_5_1
    class: background
    instance_id: 0
    position_m: [16, 4.9, 0]
    parts:
      - {shape: box, position_m: [-0.43, -2.38, 1.5], size_m: [0.04, 0.04, 3]}
      - {shape: box, position_m: [-0.43, 2.38, 1.5], size_m: [0.04, 0.04, 3]}
      - {shape: box, position_m: [0.43, -2.38, 1.5], size_m: [0.04, 0.04, 3]}
      - {shape: box, position_m: [0.43, 2.38, 1.5], size_m: [0.04, 0.04, 3]}
      - {shape: box, position_m: [0, 0, 0.1], size_m: [0.9, 4.8, 0.03]}
      - {shape: box, position_m: [0.003, -2.12, 0.268], size_m: [0.78, 0.36, 0.306]}
      - {shape: box, position_m: [-0.025, -1.681, 0.243], size_m: [0.78, 0.4, 0.257]}
      - {shape: box, position_m: [0.026, -1.134, 0.244], size_m: [0.78, 0.272, 0.257]}
      - {shape: box, position_m: [-0.031, -0.739, 0.27], size_m: [0.78, 0.32, 0.31]}
      - {shape: box, position_m: [-0.004, -0.102, 0.218], size_m: [0.78, 0.497, 0.207]}
      - {shape: box, position_m: [0, 0.52, 0.308], size_m: [0.78, 0.346, 0.386]}
      - {shape: box, position_m: [-0.014, 0.974, 0.279], size_m: [0.78, 0.389, 0.329]}
      - {shape: box, position_m: [0.001, 1.573, 0.267], size_m: [0.78, 0.446, 0.303]}
      - {shape: box, position_m: [0, 0, 0.812], size_m: [0.9, 4.8, 0.03]}
      - {shape: box, position_m: [0.045, -2.089, 0.98], size_m: [0.78, 0.421, 0.304]}
      - {shape: box, position_m: [0.011, -1.572, 0.944], size_m: [0.78, 0.445, 0.233]}
      - {shape: box, position_m: [0.029, -1.072, 1.005], size_m: [0.78, 0.36, 0.355]}
      - {shape: box, position_m: [-0.028, -0.529, 0.976], size_m: [0.78, 0.309, 0.298]}
      - {shape: box, position_m: [0.01, -0.021, 0.931], size_m: [0.78, 0.375, 0.207]}
      - {shape: box, position_m: [-0.032, 0.555, 1.015], size_m: [0.78, 0.393, 0.375]}
      - {shape: box, position_m: [-0.007, 0.96, 0.977], size_m: [0.78, 0.254, 0.299]}
      - {shape: box, position_m: [-0.043, 1.383, 1.007], size_m: [0.78, 0.316, 0.36]}
      - {shape: box, position_m: [0.029, 1.968, 0.982], size_m: [0.78, 0.392, 0.309]}
      - {shape: box, position_m: [0, 0, 1.525], size_m: [0.9, 4.8, 0.03]}
      - {shape: box, position_m: [-0.046, -2.157, 1.671], size_m: [0.78, 0.287, 0.262]}
      - {shape: box, position_m: [-0.024, -1.698, 1.693], size_m: [0.78, 0.405, 0.305]}
      - {shape: box, position_m: [-0.033, -1.191, 1.722], size_m: [0.78, 0.272, 0.364]}
      - {shape: box, position_m: [0.033, -0.809, 1.709], size_m: [0.78, 0.29, 0.338]}
      - {shape: box, position_m: [-0.014, -0.325, 1.681], size_m: [0.78, 0.265, 0.282]}
      - {shape: box, position_m: [-0.001, 0.148, 1.644], size_m: [0.78, 0.493, 0.208]}
      - {shape: box, position_m: [-0.004, 0.845, 1.654], size_m: [0.78, 0.497, 0.229]}
      - {shape: box, position_m: [0.039, 1.422, 1.664], size_m: [0.78, 0.26, 0.248]}
      - {shape: box, position_m: [-0.008, 1.804, 1.67], size_m: [0.78, 0.348, 0.26]}
      - {shape: box, position_m: [0, 0, 2.238], size_m: [0.9, 4.8, 0.03]}
      - {shape: box, position_m: [0.026, -2.171, 2.452], size_m: [0.78, 0.259, 0.399]}
      - {shape: box, position_m: [0.005, -1.691, 2.378], size_m: [0.78, 0.307, 0.251]}
      - {shape: box, position_m: [-0.014, -1.256, 2.446], size_m: [0.78, 0.365, 0.386]}
      - {shape: box, position_m: [-0.046, -0.708, 2.414], size_m: [0.78, 0.495, 0.322]}
      - {shape: box, position_m: [-0.016, -0.124, 2.358], size_m: [0.78, 0.412, 0.212]}
      - {shape: box, position_m: [0.039, 0.504, 2.412], size_m: [0.78, 0.466, 0.318]}
      - {shape: box, position_m: [-0.012, 1.054, 2.437], size_m: [0.78, 0.348, 0.369]}
      - {shape: box, position_m: [-0.032, 1.586, 2.387], size_m: [0.78, 0.304, 0.269]}
      - {shape: box, position_m: [-0.029, 2.044, 2.373], size_m: [0.78, 0.291, 0.241]}
      - {shape: box, position_m: [0, 0, 2.95], size_m: [0.9, 4.8, 0.03]}
  - name: shelf_5_2
    class: background
    instance_id: 0
    position_m: [16, 11.6, 0]
    parts:
      - {shape: box, position_m: [-0.43, -2.38, 1.5], size_m: [0.04, 0.04, 3]}
      - {shape: box, position_m: [-0.43, 2.38, 1.5], size_m: [0.04, 0.04, 3]}
      - {shape: box, position_m: [0.43, -2.38, 1.5], size_m: [0.04, 0.04, 3]}
      - {shape: box, position_m: [0.43, 2.38, 1.5], size_m: [0.04, 0.04, 3]}
      - {shape: box, position_m: [0, 0, 0.1], size_m: [0.9, 4.8, 0.03]}
      - {shape: box, position_m: [0.049, -2.136, 0.26], size_m: [0.78, 0.327, 0.289]}
      - {shape: box, position_m: [-0.012, -1.554, 0.235], size_m: [0.78, 0.466, 0.241]}
      - {shape: box, position_m: [-0.023, -1.045, 0.251], size_m: [0.78, 0.423, 0.273]}
      - {shape: box, position_m: [-0.011, -0.632, 0.241], size_m: [0.78, 0.296, 0.252]}
      - {shape: box, position_m: [-0.014, -0.036, 0.242], size_m: [0.78, 0.429, 0.254]}
      - {shape: box, position_m: [0.027, 0.502, 0.251], size_m: [0.78, 0.484, 0.272]}
      - {shape: box, position_m: [-0.018, 1.177, 0.217], size_m: [0.78, 0.477, 0.204]}
      - {shape: box, position_m: [-0.017, 1.677, 0.303], size_m: [0.78, 0.271, 0.376]}
      - {shape: box, position_m: [0, 0, 0.812], size_m: [0.9, 4.8, 0.03]}
      - {shape: box, position_m: [-0.011, -2.11, 0.933], size_m: [0.78, 0.38, 0.211]}
      - {shape: box, position_m: [0.01, -1.692, 0.943], size_m: [0.78, 0.26, 0.23]}
      - {shape: box, position_m: [0.004, -1.342, 0.97], size_m: [0.78, 0.328, 0.285]}
      - {shape: box, position_m: [0.023, -0.887, 0.954], size_m: [0.78, 0.427, 0.252]}
      - {shape: box, position_m: [-0.022, -0.347, 0.948], size_m: [0.78, 0.287, 0.241]}
      - {shape: box, position_m: [0.037, 0.164, 0.966], size_m: [0.78, 0.351, 0.277]}
      - {shape: box, position_m: [-0.028, 0.597, 0.962], size_m: [0.78, 0.323, 0.269]}
      - {shape: box, position_m: [0.007, 0.944, 0.991], size_m: [0.78, 0.256, 0.326]}
      - {shape: box, position_m: [0.017, 1.531, 0.957], size_m: [0.78, 0.494, 0.26]}
      - {shape: box, position_m: [0, 0, 1.525], size_m: [0.9, 4.8, 0.03]}
      - {shape: box, position_m: [0.017, -2.148, 1.709], size_m: [0.78, 0.304, 0.338]}
      - {shape: box, position_m: [0.013, -1.521, 1.663], size_m: [0.78, 0.467, 0.247]}
      - {shape: box, position_m: [-0.044, -1.041, 1.679], size_m: [0.78, 0.357, 0.278]}
      - {shape: box, position_m: [-0.022, -0.57, 1.69], size_m: [0.78, 0.332, 0.299]}
      - {shape: box, position_m: [-0.033, -0.147, 1.688], size_m: [0.78, 0.351, 0.295]}
      - {shape: box, position_m: [-0.016, 0.366, 1.649], size_m: [0.78, 0.31, 0.219]}
      - {shape: box, position_m: [0.02, 0.799, 1.698], size_m: [0.78, 0.288, 0.317]}
      - {shape: box, position_m: [-0.011, 1.316, 1.642], size_m: [0.78, 0.425, 0.205]}
      - {shape: box, position_m: [-0.045, 1.785, 1.68], size_m: [0.78, 0.266, 0.281]}
      - {shape: box, position_m: [0, 0, 2.238], size_m: [0.9, 4.8, 0.03]}
      - {shape: box, position_m: [-0.017, -2.102, 2.399], size_m: [0.78, 0.396, 0.294]}
      - {shape: box, position_m: [0.039, -1.675, 2.387], size_m: [0.78, 0.256, 0.269]}
      - {shape: box, position_m: [-0.031, -1.226, 2.419], size_m: [0.78, 0.315, 0.334]}
      - {shape: box, position_m: [-0.014, -0.723, 2.448], size_m: [0.78, 0.404, 0.391]}
      - {shape: box, position_m: [0.013, -0.113, 2.43], size_m: [0.78, 0.486, 0.354]}
      - {shape: box, position_m: [-0.022, 0.481, 2.394], size_m: [0.78, 0.353, 0.283]}
      - {shape: box, position_m: [0.041, 1.108, 2.391], size_m: [0.78, 0.47, 0.276]}
      - {shape: box, position_m: [-0.019, 1.543, 2.403], size_m: [0.78, 0.284, 0.301]}
      - {shape: box, position_m: [-0.031, 2.054, 2.367], size_m: [0.78, 0.494, 0.23]}
      - {shape: box, position_m: [0, 0, 2.95], size_m: [0.9, 4.8, 0.03]}
  - name: shelf_6_1
    class: background
    instance_id: 0
    position_m: [19, 4.9, 0]
    parts:
      - {shape: box, position_m: [-0.43, -2.38, 1.5], size_m: [0.04, 0.04, 3]}
      - {shape: box, position_m: [-0.43, 2.38, 1.5], size_m: [0.04, 0.04, 3]}
      - {shape: box, position_m: [0.43, -2.38, 1.5], size_m: [0.04, 0.04, 3]}
      - {shape: box, position_m: [0.43, 2.38, 1.5], size_m: [0.04, 0.04, 3]}
      - {shape: box, position_m: [0, 0, 0.1], size_m: [0.9, 4.8, 0.03]}
      - {shape: box, position_m: [-0.05, -2.09, 0.238], size_m: [0.78, 0.42, 0.247]}
      - {shape: box, position_m: [-0.001, -1.547, 0.239], size_m: [0.78, 0.348, 0.248]}
      - {shape: box, position_m: [0.006, -0.999, 0.277], size_m: [0.78, 0.387, 0.325]}
      - {shape: box, position_m: [-0.015, -0.343, 0.248], size_m: [0.78, 0.492, 0.267]}
      - {shape: box, position_m: [0.02, 0.294, 0.287], size_m: [0.78, 0.328, 0.343]}
      - {shape: box, position_m: [-0.034, 0.891, 0.297], size_m: [0.78, 0.491, 0.365]}
      - {shape: box, position_m: [-0.013, 1.497, 0.271], size_m: [0.78, 0.373, 0.313]}
      - {shape: box, position_m: [-0.026, 2.009, 0.268], size_m: [0.78, 0.437, 0.307]}
      - {shape: box, position_m: [0, 0, 0.812], size_m: [0.9, 4.8, 0.03]}
      - {shape: box, position_m: [0.001, -2.134, 0.945], size_m: [0.78, 0.331, 0.236]}
      - {shape: box, position_m: [-0.04, -1.761, 0.934], size_m: [0.78, 0.266, 0.214]}
      - {shape: box, position_m: [0.027, -1.298, 0.973], size_m: [0.78, 0.278, 0.29]}
      - {shape: box, position_m: [0.037, -0.867, 1.014], size_m: [0.78, 0.291, 0.373]}
      - {shape: box, position_m: [0.03, -0.504, 0.978], size_m: [0.78, 0.313, 0.301]}
      - {shape: box, position_m: [0.022, -0.005, 0.953], size_m: [0.78, 0.429, 0.25]}
      - {shape: box, position_m: [0.034, 0.492, 1.003], size_m: [0.78, 0.333, 0.352]}
      - {shape: box, position_m: [0.021, 1.07, 0.97], size_m: [0.78, 0.392, 0.284]}
      - {shape: box, position_m: [-0.037, 1.67, 1.008], size_m: [0.78, 0.458, 0.36]}
      - {shape: box, position_m: [0, 0, 1.525], size_m: [0.9, 4.8, 0.03]}
      - {shape: box, position_m: [-0.032, -2.091, 1.663], size_m: [0.78, 0.417, 0.246]}
      - {shape: box, position_m: [0.047, -1.632, 1.734], size_m: [0.78, 0.396, 0.388]}
      - {shape: box, position_m: [0.013, -1.146, 1.682], size_m: [0.78, 0.422, 0.284]}
      - {shape: box, position_m: [-0.045, -0.564, 1.739], size_m: [0.78, 0.483, 0.398]}
      - {shape: box, position_m: [-0.021, 0.01, 1.644], size_m: [0.78, 0.28, 0.208]}
      - {shape: box, position_m: [-0.017, 0.596, 1.652], size_m: [0.78, 0.498, 0.224]}
      - {shape: box, position_m: [-0.013, 1.093, 1.688], size_m: [0.78, 0.386, 0.297]}
      - {shape: box, position_m: [-0.022, 1.623, 1.724], size_m: [0.78, 0.45, 0.368]}
      - {shape: box, position_m: [0.048, 2.178, 1.717], size_m: [0.78, 0.404, 0.353]}
      - {shape: box, position_m: [0, 0, 2.238], size_m: [0.9, 4.8, 0.03]}
      - {shape: box, position_m: [0.03, -2.088, 2.407], size_m: [0.78, 0.424, 0.309]}
      - {shape: box, position_m: [0.043, -1.65, 2.363], size_m: [0.78, 0.294, 0.221]}
      - {shape: box, position_m: [-0.018, -1.217, 2.365], size_m: [0.78, 0.372, 0.224]}
      - {shape: box, position_m: [0.013, -0.781, 2.367], size_m: [0.78, 0.391, 0.229]}
      - {shape: box, position_m: [-0.013, -0.327, 2.401], size_m: [0.78, 0.307, 0.296]}
      - {shape: box, position_m: [0.039, 0.059, 2.359], size_m: [0.78, 0.263, 0.213]}
      - {shape: box, position_m: [-0.002, 0.437, 2.371], size_m: [0.78, 0.27, 0.236]}
      - {shape: box, position_m: [-0.002, 0.972, 2.439], size_m: [0.78, 0.301, 0.373]}
      - {shape: box, position_m: [-0.044, 1.481, 2.392], size_m: [0.78, 0.452, 0.279]}
      - {shape: box, position_m: [-0.022, 2.074, 2.415], size_m: [0.78, 0.414, 0.325]}
      - {shape: box, position_m: [0, 0, 2.95], size_m: [0.9, 4.8, 0.03]}
  - name: shelf_6_2
    class: background
    instance_id: 0
    position_m: [19, 11.6, 0]
    parts:
      - {shape: box, position_m: [-0.43, -2.38, 1.5], size_m: [0.04, 0.04, 3]}
      - {shape: box, position_m: [-0.43, 2.38, 1.5], size_m: [0.04, 0.04, 3]}
      - {shape: box, position_m: [0.43, -2.38, 1.5], size_m: [0.04, 0.04, 3]}
      - {shape: box, position_m: [0.43, 2.38, 1.5], size_m: [0.04, 0.04, 3]}
      - {shape: box, position_m: [0, 0, 0.1], size_m: [0.9, 4.8, 0.03]}
      - {shape: box, position_m: [-0.006, -2.067, 0.314], size_m: [0.78, 0.466, 0.399]}
      - {shape: box, position_m: [-0.047, -1.401, 0.233], size_m: [0.78, 0.431, 0.235]}
      - {shape: box, position_m: [-0.014, -0.962, 0.222], size_m: [0.78, 0.28, 0.215]}
      - {shape: box, position_m: [-0.049, -0.458, 0.266], size_m: [0.78, 0.328, 0.303]}
      - {shape: box, position_m: [0.003, 0.043, 0.216], size_m: [0.78, 0.49, 0.202]}
      - {shape: box, position_m: [-0.01, 0.724, 0.289], size_m: [0.78, 0.448, 0.347]}
      - {shape: box, position_m: [0.049, 1.387, 0.292], size_m: [0.78, 0.457, 0.354]}
      - {shape: box, position_m: [0.021, 1.929, 0.255], size_m: [0.78, 0.488, 0.28]}
      - {shape: box, position_m: [0, 0, 0.812], size_m: [0.9, 4.8, 0.03]}
      - {shape: box, position_m: [0.008, -2.061, 0.93], size_m: [0.78, 0.477, 0.205]}
      - {shape: box, position_m: [0.016, -1.554, 0.964], size_m: [0.78, 0.347, 0.274]}
      - {shape: box, position_m: [-0.015, -0.997, 0.991], size_m: [0.78, 0.341, 0.328]}
      - {shape: box, position_m: [-0.041, -0.483, 0.96], size_m: [0.78, 0.476, 0.264]}
      - {shape: box, position_m: [0.024, 0.09, 0.949], size_m: [0.78, 0.435, 0.242]}
      - {shape: box, position_m: [-0.039, 0.677, 0.945], size_m: [0.78, 0.42, 0.235]}
      - {shape: box, position_m: [-0.049, 1.134, 0.971], size_m: [0.78, 0.338, 0.286]}
      - {shape: box, position_m: [0.004, 1.629, 0.96], size_m: [0.78, 0.351, 0.264]}
      - {shape: box, position_m: [0, 0, 1.525], size_m: [0.9, 4.8, 0.03]}
      - {shape: box, position_m: [-0.018, -2.149, 1.728], size_m: [0.78, 0.301, 0.376]}
      - {shape: box, position_m: [-0.007, -1.659, 1.739], size_m: [0.78, 0.277, 0.398]}
      - {shape: box, position_m: [0.021, -1.126, 1.681], size_m: [0.78, 0.305, 0.282]}
      - {shape: box, position_m: [0.045, -0.729, 1.708], size_m: [0.78, 0.318, 0.335]}
      - {shape: box, position_m: [0.049, -0.307, 1.676], size_m: [0.78, 0.296, 0.271]}
      - {shape: box, position_m: [0.014, 0.125, 1.678], size_m: [0.78, 0.409, 0.276]}
      - {shape: box, position_m: [0.036, 0.624, 1.729], size_m: [0.78, 0.404, 0.378]}
      - {shape: box, position_m: [-0.039, 1.189, 1.697], size_m: [0.78, 0.376, 0.314]}
      - {shape: box, position_m: [0.017, 1.806, 1.685], size_m: [0.78, 0.422, 0.291]}
      - {shape: box, position_m: [0, 0, 2.238], size_m: [0.9, 4.8, 0.03]}
      - {shape: box, position_m: [0.01, -2.127, 2.376], size_m: [0.78, 0.346, 0.246]}
      - {shape: box, position_m: [0.013, -1.6, 2.356], size_m: [0.78, 0.379, 0.206]}
      - {shape: box, position_m: [0.043, -1.072, 2.412], size_m: [0.78, 0.398, 0.319]}
      - {shape: box, position_m: [0.024, -0.609, 2.452], size_m: [0.78, 0.367, 0.399]}
      - {shape: box, position_m: [-0.01, -0.096, 2.451], size_m: [0.78, 0.434, 0.398]}
      - {shape: box, position_m: [-0.001, 0.486, 2.452], size_m: [0.78, 0.282, 0.398]}
      - {shape: box, position_m: [0.044, 0.954, 2.417], size_m: [0.78, 0.46, 0.33]}
      - {shape: box, position_m: [0.049, 1.624, 2.404], size_m: [0.78, 0.449, 0.302]}
      - {shape: box, position_m: [-0.025, 2.146, 2.424], size_m: [0.78, 0.468, 0.342]}
      - {shape: box, position_m: [0, 0, 2.95], size_m: [0.9, 4.8, 0.03]}
  - name: person_1
    class: person
    instance_id: 1
    position_m: [17.5, 13, 0]
    rpy_deg: [0, 0, 180]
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
  - name: person_2
    class: person
    instance_id: 2
    position_m: [2.5, 12, 0]
    rpy_deg: [0, 0, -45]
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
      - {shape: capsule, position_m: [0, -0.309, 1.769], rpy_deg: [20, 0, 0], radius_m: 0.051, length_m: 0.514}
  - name: person_3
    class: person
    instance_id: 3
    position_m: [21, 3, 0]
    rpy_deg: [0, 0, 90]
    parts:
      - {shape: capsule, position_m: [0, 0.094, 0.434], radius_m: 0.066, length_m: 0.735}
      - {shape: capsule, position_m: [0, -0.094, 0.434], radius_m: 0.066, length_m: 0.735}
      - {shape: box, position_m: [0, 0, 0.877], size_m: [0.207, 0.339, 0.151]}
      - {shape: capsule, position_m: [0, 0, 1.15], radius_m: 0.151, length_m: 0.283}
      - {shape: capsule, position_m: [0, 0, 1.348], rpy_deg: [90, 0, 0], radius_m: 0.066, length_m: 0.283}
      - {shape: cylinder, position_m: [0, 0, 1.471], radius_m: 0.047, length_m: 0.094}
      - {shape: sphere, position_m: [0.009, 0, 1.565], radius_m: 0.104}
      - {shape: sphere, position_m: [0.085, 0, 1.546], radius_m: 0.024}
      - {shape: capsule, position_m: [0, 0.236, 1.056], rpy_deg: [-6, 0, 0], radius_m: 0.047, length_m: 0.519}
      - {shape: capsule, position_m: [0, -0.236, 1.056], rpy_deg: [6, 0, 0], radius_m: 0.047, length_m: 0.519}
  - name: teddy_bear_1
    class: "teddy bear"
    instance_id: 4
    position_m: [11.6, 8, 0]
    parts:
      - {shape: sphere, position_m: [0, 0, 0.35], radius_m: 0.3}
      - {shape: sphere, position_m: [0, 0, 0.85], radius_m: 0.22}
      - {shape: sphere, position_m: [0, 0.15, 1.03], radius_m: 0.07}
      - {shape: sphere, position_m: [0, -0.15, 1.03], radius_m: 0.07}
      - {shape: capsule, position_m: [0.15, 0.28, 0.5], rpy_deg: [0, 40, 0], radius_m: 0.08, length_m: 0.3}
      - {shape: capsule, position_m: [0.15, -0.28, 0.5], rpy_deg: [0, 40, 0], radius_m: 0.08, length_m: 0.3}
  - name: pallet_1
    class: background
    instance_id: 0
    position_m: [22.5, 6, 0]
    parts:
      - {shape: box, position_m: [0, 0, 0.07], size_m: [1.2, 1, 0.14]}
      - {shape: box, position_m: [0, 0, 0.5], size_m: [1, 0.9, 0.7]}
  - name: pallet_2
    class: background
    instance_id: 0
    position_m: [22.5, 7.4, 0]
    parts:
      - {shape: box, position_m: [0, 0, 0.07], size_m: [1.2, 1, 0.14]}
  - name: pallet_3
    class: background
    instance_id: 0
    position_m: [22.5, 8.8, 0]
    parts:
      - {shape: box, position_m: [0, 0, 0.07], size_m: [1.2, 1, 0.14]}
      - {shape: box, position_m: [0, 0, 0.5], size_m: [1, 0.9, 0.7]}
  - name: pallet_4
    class: background
    instance_id: 0
    position_m: [22.5, 10.2, 0]
    parts:
      - {shape: box, position_m: [0, 0, 0.07], size_m: [1.2, 1, 0.14]}
  - name: pallet_5
    class: background
    instance_id: 0
    position_m: [22.5, 11.6, 0]
    parts:
      - {shape: box, position_m: [0, 0, 0.07], size_m: [1.2, 1, 0.14]}
      - {shape: box, position_m: [0, 0, 0.5], size_m: [1, 0.9, 0.7]}
  - name: forklift_1
    class: background
    instance_id: 0
    position_m: [8.5, 8.2, 0]
    rpy_deg: [0, 0, 90]
    parts:
      - {shape: box, position_m: [0, 0, 0.6], size_m: [1.4, 2.2, 1]}
      - {shape: box, position_m: [0.8, 0, 1.3], size_m: [0.08, 0.9, 2.4]}
      - {shape: box, position_m: [1.2, 0, 0.1], size_m: [0.8, 0.9, 0.05]}
      - {shape: cylinder, position_m: [-0.55, -0.75, 0.3], rpy_deg: [90, 0, 0], radius_m: 0.3, length_m: 0.25}
      - {shape: cylinder, position_m: [-0.55, 0.75, 0.3], rpy_deg: [90, 0, 0], radius_m: 0.3, length_m: 0.25}
      - {shape: cylinder, position_m: [0.55, -0.75, 0.3], rpy_deg: [90, 0, 0], radius_m: 0.3, length_m: 0.25}
      - {shape: cylinder, position_m: [0.55, 0.75, 0.3], rpy_deg: [90, 0, 0], radius_m: 0.3, length_m: 0.25}
# Privileged ground truth: the harness's metrics read it, the onboard side never does.
targets:
  - {class: person, instance_id: 1, position_m: [17.5, 13, 0.85], roi_margin_m: 1}
