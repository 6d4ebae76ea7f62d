waypoints:
  - {n_m: 1, e_m: 0, h_m: 10}
simulation: {controller_rate_hz: 1e-9}
