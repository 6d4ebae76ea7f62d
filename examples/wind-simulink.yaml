# The Simulink blocks as MathWorks ships them, for comparison with a Simulink run: held noise with
# Ts = 0.1 s and the block's default seeds 23341..23344, MIL-F-8785C, the (+q -r) variant, and the
# distance-shaped Discrete Wind Gust Model (d = 80 m on w) with a second, cancelling block.
# At hover the floored airspeed (~1 m/s) would make the 80 m gust rise over 80 s, so by the cancelling
# block at 12 s it has reached only ~0.13 m/s: why the thesis's gust cannot have been this (errata 22).
wind:
  constant: {speed_mps: 1.0, from_deg: 315}
  turbulence:
    model: dryden
    spec: mil-f-8785c
    mode: zoh
    noise_sample_time_s: 0.1
    seed: 23341
    w20_mps: 7.716667
    rates: true
    rate_variant: "+q-r"
    wingspan_m: 0.55
  gusts:
    - {start_s: 5.0, end_s: 12.0, peak_ned_mps: [0, 0, 7], length_m: [120, 120, 80]}
  airspeed_floor_mps: 1.0
