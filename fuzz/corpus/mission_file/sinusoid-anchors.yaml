name: &n sinusoid
description: *n
vehicle: iris
reference: {type: sinusoidal-altitude, n_m: 0, e_m: 0, mean_h_m: 10, amplitude_m: 1, omega_radps: 0.5, psi_deg: 0}
controller: {type: direct-adaptive, altitude: &alt {gamma_c_m: 5}}
wind: {turbulence: {model: none}}
simulation: {duration_s: 20}
