# A second IRIS with realistic inertias: the values of PX4's Gazebo SITL "iris" model
# (base link 1.5 kg, inertia diag(0.029125, 0.029125, 0.055225) kg m^2, rotor izz 4.26041e-5,
# motorConstant 5.84e-6 N s^2, momentConstant 0.06 m (b = 0.06 k_t), maxRotVelocity 1100 rad/s,
# rotors at (+-0.13, +-0.22 front / +-0.20 back) m, time constants 0.0125 s up / 0.025 s down).
# Purpose: a robustness check of designs made for Table 3.1 (errata section 4: the physical IRIS
# has 7-11 times the thesis's inertias and half its k_t). Not a thesis value.
# Choices: I_xz = 0 (the SDF has none); k_m = 1 / 0.025 s = 40 1/s (the slower, spin-down time
# constant, since (3.23) has one gain); drag k_s, k_u kept at the thesis's 0.25 kg/m (Gazebo's
# iris has no body drag).
name: iris_px4_sitl
mass_kg: 1.5
g_mps2: 9.81
ixx_kgm2: 0.029125
iyy_kgm2: 0.029125
izz_kgm2: 0.055225
ixz_kgm2: 0.0
i_r_kgm2: 4.26041e-5
k_t_ns2: 5.84e-6
b_nms2: 3.504e-7
l_phi_f_m: 0.22
l_phi_b_m: 0.20
l_theta_f_m: 0.13
l_theta_b_m: 0.13
k_s_kg_per_m: 0.25
k_u_kg_per_m: 0.25
k_m_per_s: 40.0
omega_min_radps: 0.0
omega_max_radps: 1100.0
drag_frame: inertial
rotor_reaction_torque: false
