link:
  node_id: 10
  autopilot_node_id: 10
