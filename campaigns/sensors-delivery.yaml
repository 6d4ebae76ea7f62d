# The package delivery (thesis Section 3.3.1) flown on estimates (docs/estimation.md "How far
# the tracking error grows"): every registered controller with the rtk and the gps sensor
# profile over the sensor seeds 1-20; the tracking error against the truth.
# sensors-delivery-ideal.yaml flies the same controllers on the true state beside it.
# `arclmi campaign run` flies the ARC-LMI family (the built-in mission's design values are
# theirs); scripts/sensor-sweeps.sh flies every registered controller on the same samples
# (build/bench/envelope_sweep --controllers all, each other controller with its defaults).
#   nice -n 10 scripts/sensor-sweeps.sh        (the tables of the docs)
#   arclmi campaign run campaigns/sensors-delivery.yaml --out results/sensors-delivery
campaign:
  name: sensors-delivery
  description: "package delivery on rtk and gps estimates, sensor seeds 1-20, the ARC-LMI family (every controller: scripts/sensor-sweeps.sh)"
  mission: package-delivery
  controllers: [arc-lmi, direct-adaptive, drc]
  seed: 14
  runs: 1
  grid:
    sensors.profile: [rtk, gps]
    sensors.seed: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20]
