# 3DR IRIS quadrotor, X configuration: thesis Table 3.1 (Kun 2015, Section 3.3).
# Frames: body FRD; rotors 1 front-right, 2 front-left, 3 back-left, 4 back-right
# (rotors 1 and 3 spin counter-clockwise seen from above). See docs/conventions.md.
# Note (errata section 4): these inertias belong to a 0.468 kg quadrotor; they reproduce the
# thesis, not the physical IRIS.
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
# Assumptions (not in the thesis): no idle speed; 750 rad/s keeps the thesis missions clear of
# the limit (errata section 3; T/W = 3.1 bare).
omega_min_radps: 0.0
omega_max_radps: 750.0
drag_frame: inertial      # (3.4): k_s on N, E and k_u on D of the air-relative velocity
rotor_reaction_torque: false   # neglected, as in the thesis (Appendix B)
