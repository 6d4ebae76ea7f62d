# The building inspection (thesis Section 3.3.2: Dryden turbulence and a 7 m/s gust) flown on
# estimates (docs/estimation.md "How far the tracking error grows"): every
# registered controller with the rtk and the gps sensor profile over the Dryden seeds 1-20, each
# with a sensor seed drawn per sample (every controller flies the same draws).
# sensors-inspection-ideal.yaml flies the same Dryden seeds on the true state beside it.
# `arclmi campaign run` flies the ARC-LMI family (the built-in mission's design values are
# theirs); scripts/sensor-sweeps.sh flies every registered controller on the same samples
# (build/bench/envelope_sweep --controllers all, each other controller with its defaults).
#   nice -n 10 scripts/sensor-sweeps.sh        (the tables of the docs)
#   arclmi campaign run campaigns/sensors-inspection.yaml --out results/sensors-inspection
campaign:
  name: sensors-inspection
  description: "building inspection on rtk and gps estimates, Dryden seeds 1-20, the ARC-LMI family (every controller: scripts/sensor-sweeps.sh)"
  mission: building-inspection
  controllers: [arc-lmi, direct-adaptive, drc]
  seed: 14
  runs: 1
  grid:
    sensors.profile: [rtk, gps]
    wind.turbulence.seed: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20]
  vary:
    sensors.seed: seed
