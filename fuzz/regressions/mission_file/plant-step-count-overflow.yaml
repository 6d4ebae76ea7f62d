waypoints:
  - {n_m: 1, e_m: 0, h_m: 10}
simulation: {plant_dt_s: 1e-300, controller_rate_hz: 1e300, duration_s: 1e6}
