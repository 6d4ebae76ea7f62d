# Thesis Example 2 (building inspection, Section 3.3.2): turbulent air and a 7 m/s downward gust
# from 6 s to 12 s (Fig. 3.21 caption; the text says 5 s, errata item 24), on top of the 1 m/s
# north-west wind. W20, Ts, the wingspan, the sign variant and the gust shaping are not in the
# thesis: these are our choices (docs/wind.md). 15 kt = light turbulence, the MathWorks default.
wind:
  constant: {speed_mps: 1.0, from_deg: 315}
  turbulence: {model: dryden, spec: mil-f-8785c, w20_mps: 7.7, seed: 42}
  gusts:
    - {start_s: 6.0, end_s: 12.0, peak_ned_mps: [0, 0, 7], rise_s: 1.0, fall_s: 1.0}
