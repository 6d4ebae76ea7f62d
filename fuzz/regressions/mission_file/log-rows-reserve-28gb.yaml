waypoints:
  - {n_m: 1, e_m: 0, h_m: 10}
simulation: {duration_s: 1e6}
