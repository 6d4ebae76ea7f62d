# Thesis Section 3.3.1 (Figures 3.9-3.15): carry a 0.5 kg package from 10 m down to 5 m, release
# it, climb back to 10 m, in a 1 m/s wind. The same flight as `arclmi run package-delivery`
# (src/scenario/missions.cpp gives the reason for every value the thesis leaves open).
# Run: arclmi run scenarios/package-delivery.yaml --out results/delivery
# Copy this file and change the waypoints, payload and wind to fly your own mission;
# docs/missions.md "Mission files" lists every key with its unit and range.
name: package-delivery
description: "Section 3.3.1: 10 m -> 5 m, release 0.5 kg, back to 10 m in a 1 m/s wind"

vehicle: iris              # Table 3.1 with omega_max = 750 rad/s, or a mapping as vehicles/iris.yaml

payload:
  mass_kg: 0.5             # Table 3.1 package; no release_time_s: released by the waypoint action

wind:                      # the wind: section of docs/wind.md
  constant: {speed_mps: 1.0, from_deg: 315}   # from the north-west (captions of Figs. 3.13, 3.16)

controller:
  type: arc-lmi            # a name of `arclmi list`, or a list of them (a comparison)
  altitude: {gamma_c_m: 5} # any design value of DefaultAutopilotConfig may be overridden

guidance:
  a_per_s: 0.5             # [1/s] fixed a of (3.81)
  heading_a_per_s: 0.5     # [1/s] a of Algorithm 1
  reached_radius_m: 0.25   # [m]
  heading_min_horizontal_m: 0.5

waypoints:                 # N, E, h [m]; hold [s] after arrival; action during the hold
  - {n_m: 5,  e_m: 0, h_m: 7.5}
  - {n_m: 10, e_m: 0, h_m: 5,  hold_s: 4, action: release-payload, action_delay_s: 2}
  - {n_m: 15, e_m: 0, h_m: 7.5}
  - {n_m: 20, e_m: 0, h_m: 10, hold_s: 3}

start: {n_m: 0, e_m: 0, h_m: 10, psi_deg: 0}   # hovering

simulation:
  duration_s: 60
  plant_dt_s: 0.001        # RK4 step of the plant
  controller_rate_hz: 1000 # 1 / (N plant_dt_s)
  log_period_s: 0.01

metrics:
  thesis_max_position_error_m: 0.1   # the thesis's claim, drawn in the error figure
