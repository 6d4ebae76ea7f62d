# Thesis Section 3.3.2 (Figures 3.18-3.23): a 0.25 kg camera on board, around a right-angle corner
# of a building at 10 m, in Dryden turbulence and a 7 m/s downward gust from 6 s to 12 s. The same
# flight as `arclmi run building-inspection` (--seed N overrides the turbulence seed).
# Run: arclmi run scenarios/building-inspection.yaml --out results/inspection
name: building-inspection
description: "Section 3.3.2: 0.25 kg around a building corner in Dryden turbulence and a 7 m/s gust"

vehicle: iris

payload: {mass_kg: 0.25}   # never released

wind:
  turbulence: {model: dryden, spec: mil-f-8785c, mode: exact, seed: 42}   # light: W20 = 15 kt
  gusts:
    - {start_s: 6.0, end_s: 12.0, peak_ned_mps: [0, 0, 7], rise_s: 1.0, fall_s: 1.0}

controller:
  type: arc-lmi
  altitude: {gamma_c_m: 5}

waypoints:
  - {n_m: 0,  e_m: 0,  h_m: 10}
  - {n_m: 5,  e_m: 0,  h_m: 10}
  - {n_m: 10, e_m: 0,  h_m: 10}   # the corner
  - {n_m: 10, e_m: 5,  h_m: 10}
  - {n_m: 10, e_m: 10, h_m: 10, hold_s: 5}

start: {n_m: 0, e_m: 0, h_m: 10}

simulation: {duration_s: 45, plant_dt_s: 0.001, controller_rate_hz: 1000, log_period_s: 0.01}

metrics:
  thesis_max_position_error_m: 0.2
  gust_window_s: [6, 12]

buildings:                 # [N, E, h] corners; the corner at (9, 1) is 1 m from both legs
  - {min_m: [-6, 1, 0], max_m: [9, 16, 20]}
