# The onboard configuration SIL missions fly: the vehicle's, with the link on the
# emulated CAN bus (no AF_CAN on CI machines) and a lighter camera so that whole missions
# run quickly on a 2-core machine. The planner's constants come from
# config/planner/<planner>.yaml (the mission's planner), the same files the vehicle uses.

perception:
  camera:
    depth_width_px: 424
    depth_height_px: 240

link:
  transport: emulated
  emulated_bus: /tmp/snbv-canbus
  node_id: 42
  autopilot_node_id: 10

service:
  threads:                # as on the vehicle (config/onboard.yaml)
    ingest:    {period_s: 0.0,  budget_s: 0.030, cpu: 0, priority: 20}
    planning:  {period_s: 0.0,  budget_s: 0.500, nice: 5}
    control:   {period_s: 0.02, budget_s: 0.002, cpu: 1, priority: 50}
    telemetry: {period_s: 0.1,  budget_s: 0.010, nice: 5}
  state_dir: /tmp/snbv-state
  load_snapshot: false    # every SIL mission starts with an empty map
