# Every key of the sensors section (the gps profile's values, rounded), so the fuzzer starts in it.
waypoints:
  - {n_m: 1, e_m: 0, h_m: 10}
sensors:
  profile: gps
  seed: 7
  imu:
    rate_hz: 1000
    latency_s: 0
    bias_update_period_s: 0.01
    gyro: {range_radps: 34.9, resolution_radps: 0.00106, noise_density_radps_per_rthz: 8.7e-5,
           bias_random_walk_radps2_per_rthz: 2.5e-6, bias_instability_radps: 2.1e-5,
           bias_correlation_time_s: 100, turn_on_bias_radps: [0.116, 0.116, 0.116]}
    accel: {range_mps2: 156.9, resolution_mps2: 0.0048, noise_density_mps2_per_rthz: 0.0039,
            bias_random_walk_mps3_per_rthz: 1e-4, bias_instability_mps2: 0.0049,
            bias_correlation_time_s: 100, turn_on_bias_mps2: 0.049}
  baro: {rate_hz: 50, latency_s: 0, noise_pa: 1.2, resolution_pa: 1, range_min_pa: 1000,
         range_max_pa: 120000, turn_on_offset_sigma_pa: 50, offset_random_walk_pa_per_sqrt_s: 0.2,
         home_altitude_msl_m: 200}
  mag: {rate_hz: 75, latency_s: 0, noise_gauss: 0.002, resolution_gauss: 0.00092,
        range_gauss: 1.88, hard_iron_sigma_gauss: 0, field_ned_gauss: [0.187, -0.008, 0.529]}
  gps: {rate_hz: 5, latency_s: 0.11, horizontal_white_m: 0.3, vertical_white_m: 0.5,
        horizontal_gm_sigma_m: 2.1, vertical_gm_sigma_m: 3.6, gm_correlation_time_s: 300,
        horizontal_velocity_sigma_mps: 0.085, vertical_velocity_sigma_mps: 0.17,
        north_resolution_m: 0.011, east_resolution_m: 0.0085, down_resolution_m: 0.001,
        velocity_resolution_mps: 0.01, outages_s: [[20, 30]]}
  estimator: {predict_period_s: 0.01, gps_delay_s: 0.11, alignment_s: 5, coarse_alignment_s: 1,
              gps_position_gate_sd: 5, gps_velocity_gate_sd: 5, baro_gate_sd: 5, mag_gate_sd: 3,
              output_velocity_tau_s: 0.25, output_position_tau_s: 0.25}
