# Thesis Figures 3.16-3.17: h_d = 10 + sin(0.5 t) m, 1 m/s wind, a 7 m/s downward gust from 5 s to
# 12 s, the 0.5 kg package dropped at 10 s; flown by each of the three controllers. The same run
# as `arclmi run controller-comparison`.
# Run: arclmi run scenarios/controller-comparison.yaml --out results/comparison
name: controller-comparison
description: "Figures 3.16-3.17: sinusoidal altitude, 7 m/s gust, drop at 10 s; arc-lmi, direct-adaptive, drc"

vehicle: iris

payload:
  mass_kg: 0.5
  release_time_s: 10       # dropped by the clock (Figure 3.16)

wind:
  constant: {speed_mps: 1.0, from_deg: 315}
  gusts:                   # 1-cosine rise over 1 s from 5 s, fall over 1 s from 12 s
    - {start_s: 5.0, end_s: 12.0, peak_ned_mps: [0, 0, 7], rise_s: 1.0, fall_s: 1.0}

controller:
  type: [arc-lmi, direct-adaptive, drc]   # one flight each, seed for seed
  altitude: {gamma_c_m: 5}

reference:                 # instead of waypoints
  type: sinusoidal-altitude
  n_m: 0
  e_m: 0
  mean_h_m: 10
  amplitude_m: 1
  omega_radps: 0.5
  psi_deg: 0

start: {n_m: 0, e_m: 0, h_m: 10, v_ned_mps: [0, 0, -0.5]}   # climbing at hdot_d(0) = 0.5 m/s

simulation: {duration_s: 30, plant_dt_s: 0.001, controller_rate_hz: 1000, log_period_s: 0.01}

metrics:
  gust_window_s: [5, 12]   # max |h_e| in this window
  late_window_start_s: 15  # mean |h_e| from here on
