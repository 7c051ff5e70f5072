# The onboard configuration SIL missions fly: the vehicle's, with the link on the
# emulated CAN bus (no AF_CAN on CI machines) and a lighter camera so that whole missions
# run quickly on a 2-core machine. The planner's constants come from
# config/planner/<planner>.yaml (the mission's planner), the same files the vehicle uses.
# Values that differ from the code's defaults are marked `# override:` (README.md
# "Configuration"; a test checks it).

perception:
  camera:
    depth_width_px: 424     # override: a lighter camera, so that whole missions run quickly on 2 cores
    depth_height_px: 240    # override: (as depth_width_px)

link:
  transport: emulated       # override: CI machines have no AF_CAN
  emulated_bus: /tmp/snbv-canbus  # override: a hub socket any user may create
  node_id: 42
  autopilot_node_id: 10

service:
  threads:                # as on the vehicle (config/onboard.yaml)
    ingest:    {period_s: 0.0,  budget_s: 0.030, cpu: 0, priority: 20}  # override: as config/onboard.yaml
    planning:  {period_s: 0.0,  budget_s: 0.500, nice: 5}               # override: as config/onboard.yaml
    control:   {period_s: 0.02, budget_s: 0.002, cpu: 1, priority: 50}  # override: as config/onboard.yaml
    telemetry: {period_s: 0.1,  budget_s: 0.010, nice: 5}               # override: as config/onboard.yaml
  state_dir: /tmp/snbv-state  # override: no StateDirectory outside systemd
  load_snapshot: false    # override: every SIL mission starts with an empty map
