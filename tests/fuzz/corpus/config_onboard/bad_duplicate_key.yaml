link:
  node_id: 42
  transport: emulated
  node_id: 43
