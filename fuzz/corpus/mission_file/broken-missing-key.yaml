waypoints:
  - {n_m: 1, e_m: 0}
simulation: {duration_s: long}
