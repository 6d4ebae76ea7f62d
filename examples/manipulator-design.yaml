# Single-link manipulator of thesis Section 2.3 (Lemma 2.1.1, errata items 1, 2, 5):
# z1_dot = z2, z2_dot = psi1 z1 + u with psi1 in [-1, 1]; decay rate alpha = 10 1/s.
# Expected: K = [-152.95, -20.167], beta = 69393.24, lambda_min(P) = 0.002199.
name: manipulator
alpha: 10.0                  # required decay rate [1/s]
A0: [[0, 1], [0, 0]]
B0: [[0], [1]]
uncertain:                   # one entry per psi_i; dA or dB may be omitted (zeros)
  - name: psi1
    dA: [[0, 0], [1, 0]]
    dB: [[0], [0]]
    min: -1.0
    max: 1.0
