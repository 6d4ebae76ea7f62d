waypoints:
  - {n_m: 1, e_m: 0, h_m: 10}
simulation: {log_period_s: 1e-300}
