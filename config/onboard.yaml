# snbv onboard service. Every key has a default in code; this file states the ones a
# deployment is expected to look at. A value here that differs from the code's default is
# marked `# override:` with its reason (README.md "Configuration"; a test checks it).
# `snbv_onboard --describe-config` lists every key with its meaning, unit, range and
# default; `snbv_onboard --config FILE --print-config` shows the result.

perception:
  camera:                 # RealSense D435-like (paper, Table 1)
    depth_width_px: 848
    depth_height_px: 480
    depth_hfov_deg: 87.0
    depth_vfov_deg: 58.0
    rgb_hfov_deg: 68.0
    rgb_vfov_deg: 42.0
    max_range_m: 5.0
  min_mask_score: 0.5

mapping:
  voxel_size_m: 0.10
  block_voxels: 8
  pool_blocks: 32768
  truncation_voxels: 3.0

# planning: every planner constant is in config/planner/<kind>.yaml (loaded first);
# keys put here under `planning:` override it for this vehicle.

link:
  transport: socketcan    # or serial (link.serial: device, baud) / udp (link.udp: bind, remote);
                          # autopilot: ardupilot (default) | px4 (serial/udp only): firmware_bridge/README.md
  interface: can0
  node_id: 42
  autopilot_node_id: 10
  setpoint_rate_hz: 20.0
  autopilot_timeout_s: 0.5

service:
  targets: [person]       # COCO classes to find and acquire, in order
  threads:                # the code pins nothing; a 2-core companion:
    ingest:    {period_s: 0.0,  budget_s: 0.030, cpu: 0, priority: 20}  # override: CPU 0 at SCHED_FIFO 20
    planning:  {period_s: 0.0,  budget_s: 0.500, nice: 5}               # override: nice 5, takes what is left
    control:   {period_s: 0.02, budget_s: 0.002, cpu: 1, priority: 50}  # override: CPU 1 at SCHED_FIFO 50
    telemetry: {period_s: 0.1,  budget_s: 0.010, nice: 5}               # override: nice 5, takes what is left
  frame_queue_depth: 4
  max_frame_age_s: 0.5
  stall_timeout_s: 1.0    # below the unit's WatchdogSec=2s
  state_dir: /var/lib/snbv  # the unit's StateDirectory
  load_snapshot: true
  save_snapshot: true
  log_level: info
