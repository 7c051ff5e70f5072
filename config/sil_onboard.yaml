# The onboard configuration SIL missions fly: the vehicle's, with the link on the
# emulated CAN bus (no AF_CAN on CI machines).

link:
  transport: emulated
  emulated_bus: /tmp/snbv-canbus
  node_id: 42
  autopilot_node_id: 10

service:
  state_dir: /tmp/snbv-state
