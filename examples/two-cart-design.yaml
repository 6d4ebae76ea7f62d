# Two carts on a spring (states: x1, x2 [m], v1, v2 [m/s]), each pushed by its own force
# [N per kg of cart]; uncertain spring stiffness k/m in [0.5, 2] 1/s^2, uncertain damping
# c/m in [0, 0.4] 1/s on the second cart, and an input gain of cart 2 (actuator wear) in
# [0.8, 1.2]. n = 4, m = 2, l = 3 (8 vertices).
name: two-cart
alpha: 2.0                   # required decay rate [1/s]
A0: [[0, 0, 1, 0],
     [0, 0, 0, 1],
     [0, 0, 0, 0],
     [0, 0, 0, 0]]
B0: [[0, 0],
     [0, 0],
     [1, 0],
     [0, 1]]
uncertain:
  - name: stiffness_per_mass_1ps2
    dA: [[0, 0, 0, 0],
         [0, 0, 0, 0],
         [-1, 1, 0, 0],
         [1, -1, 0, 0]]
    min: 0.5
    max: 2.0
  - name: damping_per_mass_1ps
    dA: [[0, 0, 0, 0],
         [0, 0, 0, 0],
         [0, 0, 0, 0],
         [0, 0, 0, -1]]
    min: 0.0
    max: 0.4
  - name: input_gain_2_deviation
    dB: [[0, 0],
         [0, 0],
         [0, 0],
         [0, 1]]
    min: -0.2
    max: 0.2
