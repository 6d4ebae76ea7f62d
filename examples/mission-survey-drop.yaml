# Your own mission: survey two sides of a field at 8 m, drop a 0.3 kg sensor at the far corner,
# in a 2 m/s westerly with light turbulence and a 4 m/s downward gust on the way back.
#   arclmi run examples/mission-survey-drop.yaml --out results/survey
#   arclmi compare examples/mission-survey-drop.yaml --seeds 1,2,3 --out results/survey-compare
# Every key, its unit and its range: docs/missions.md "Mission files".
name: survey-drop
description: "survey at 8 m, 0.3 kg drop at the far corner, 2 m/s wind, turbulence, gust"

vehicle: iris                     # Table 3.1 IRIS (or a mapping like vehicles/iris.yaml)

payload: {mass_kg: 0.3}           # carried from the start; released by the waypoint action below

wind:
  constant: {speed_mps: 2.0, from_deg: 270}             # blowing from the west
  turbulence: {model: dryden, spec: mil-f-8785c, seed: 1}   # light (W20 = 15 kt)
  gusts:                                                # downward, 1 s rise and fall
    - {start_s: 30, end_s: 34, peak_ned_mps: [0, 0, 4], rise_s: 1, fall_s: 1}

controller:
  type: arc-lmi                   # or direct-adaptive, drc, or a list: a comparison
  altitude: {gamma_c_m: 5}        # any design value may be overridden

waypoints:                        # N, E, h [m]; hold [s] after arrival
  - {n_m: 0,  e_m: 0,  h_m: 8}
  - {n_m: 6,  e_m: 0,  h_m: 8}
  - {n_m: 6,  e_m: 6,  h_m: 8, hold_s: 4, action: release-payload, action_delay_s: 2}
  - {n_m: 0,  e_m: 6,  h_m: 8}
  - {n_m: 0,  e_m: 0,  h_m: 8, hold_s: 2}

start: {n_m: 0, e_m: 0, h_m: 10}  # hovering, heading north

simulation: {duration_s: 60, plant_dt_s: 0.001, controller_rate_hz: 1000}

metrics: {gust_window_s: [30, 34]}
