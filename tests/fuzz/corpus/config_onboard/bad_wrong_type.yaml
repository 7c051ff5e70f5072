# A word where a number belongs.
planning:
  rrt:
    max_nodes: many
