# An input gain of uncertain sign: z1_dot = z2, z2_dot = psi1 u with psi1 in [-1, 1].
# No single gain K stabilises both u -> +u and u -> -u, so Lemma 2.1.1 has no solution:
# `arclmi design` reports "infeasible" and exits with status 1.
name: uncertain-sign-input
alpha: 10.0
A0: [[0, 1], [0, 0]]
B0: [[0], [0]]
uncertain:
  - name: input_gain
    dB: [[0], [1]]
    min: -1.0
    max: 1.0
