# A tiny scene for the mission command's checks.
name: tiny
room: {size_m: [4, 4, 3]}
start: {position_m: [1, 1, 1.2], yaw_deg: 0}
objects:
  - {name: fridge, class: refrigerator, instance_id: 1, position_m: [3, 3, 0],
     parts: [{shape: box, position_m: [0, 0, 0.9], size_m: [0.7, 0.7, 1.8]}]}
targets:
  - {class: refrigerator, instance_id: 1, position_m: [3, 3, 0.9], roi_margin_m: 0.5}
