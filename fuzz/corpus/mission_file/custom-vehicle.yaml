name: custom-vehicle
vehicle:
  name: iris
  mass_kg: 1.282            # m, bare vehicle (a package is a payload: see payload.hpp)
  g_mps2: 9.81              # g
  ixx_kgm2: 4.856e-3        # I_xx
  iyy_kgm2: 4.856e-3        # I_yy
  izz_kgm2: 8.801e-3        # I_zz
  ixz_kgm2: 2.428e-4        # I_xz (inertia matrix carries -I_xz off the diagonal, (3.7))
  i_r_kgm2: 8.801e-5        # I_r, rotor inertia about its axis
  k_t_ns2: 1.733e-5         # k_t, f_i = k_t Omega_i^2 (Table 3.1 prints the unit kg m = N s^2)
  b_nms2: 1.140e-7          # b, tau_i = b Omega_i^2 (Table 3.1 prints kg m^2 = N m s^2)
  l_phi_f_m: 0.222          # l_phi,f
  l_phi_b_m: 0.206          # l_phi,b
  l_theta_f_m: 0.130        # l_theta,f
  l_theta_b_m: 0.136        # l_theta,b
  k_s_kg_per_m: 0.250       # k_s, sideways quadratic drag
  k_u_kg_per_m: 0.250       # k_u, up/down quadratic drag
  k_m_per_s: 20.0           # k_m, motor gain (3.23)
  omega_min_radps: 0.0
  omega_max_radps: 750.0
  drag_frame: inertial      # (3.4): k_s on N, E and k_u on D of the air-relative velocity
  rotor_reaction_torque: false   # neglected, as in the thesis (Appendix B)
  payload: {mass_kg: 0.3, release_time_s: 5, release_factors: {ixx: 0.9, k_s: 0.8}}
wind:
  constant: {speed_mps: 2, from_deg: 90}
  turbulence: {model: dryden, spec: mil-hdbk-1797, w20_mps: 3, mode: zoh, seed: 7, poe: 1e-3,
               l_high_m: 533.4, wingspan_m: 0.5, noise_sample_time_s: 0.05, rates: true,
               rate_variant: "+q+r", from_deg: 10, sample_period_s: 0.02}
  gusts:
    - {start_s: 1, end_s: 4, peak_ned_mps: [1, 0, 2], length_m: [10, 20, 30]}
    - {start_s: 2, peak_ned_mps: [0, 1, 0], rise_s: 0.5, fall_s: 0}
  airspeed_floor_mps: 0.5
controller:
  type: [drc, arc-lmi]
  roll: {alpha_per_s: 16, epsilon: 0.1, delta_radps2: 2, coefficient_spread: 0.3}
  pitch: {input_gain_min_ratio: 0.85, input_gain_max_ratio: 1.2}
  yaw: {gamma_coefficients: 1, gamma_input_gain: 1e4}
  altitude: {alpha_per_s: 2.5, mass_min_ratio: 0.93604, mass_max_ratio: 1.56006, c_h_min_ratio: 0.2564, c_h_max_ratio: 1.7948, gamma_c_h: 20}
  north: {k_position_per_s: 1.5, k_velocity_per_s: 3, gamma_c1: 2, c2_min_ratio: 0.2564, c2_max_ratio: 1.7948, gamma_c2: 2}
  east: {epsilon: 1, delta_mps2: 0.8}
guidance: {a_per_s: 0.4}
waypoints:
  - {n_m: 1, e_m: 2, h_m: 8, hold_s: 1, action: none, action_delay_s: 0.5}
start: {n_m: 0, e_m: 0, h_m: 10, v_ned_mps: [0, 0, 0], psi_deg: 30}
simulation: {duration_s: 10, plant_dt_s: 0.002, controller_rate_hz: 250, log_period_s: 0.02, max_tilt_deg: 60, ground_altitude_m: 0}
metrics: {thesis_max_position_error_m: 0.2, gust_window_s: [1, 4], late_window_start_s: 5}
buildings: [{min_m: [2, 2, 0], max_m: [4, 4, 6]}]
