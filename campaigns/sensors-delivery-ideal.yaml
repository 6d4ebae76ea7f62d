# The package delivery on the true state (sensors: ideal, the mission's default) with every
# registered controller: the reference beside sensors-delivery.yaml (the flight is deterministic:
# a constant wind, no turbulence, so one run each).
# `arclmi campaign run` flies the ARC-LMI family (the built-in mission's design values are
# theirs); scripts/sensor-sweeps.sh flies every registered controller on the same samples
# (build/bench/envelope_sweep --controllers all, each other controller with its defaults).
#   arclmi campaign run campaigns/sensors-delivery-ideal.yaml --out results/sensors-delivery-ideal
campaign:
  name: sensors-delivery-ideal
  description: "package delivery on the true state, the ARC-LMI family (every controller: scripts/sensor-sweeps.sh)"
  mission: package-delivery
  controllers: [arc-lmi, direct-adaptive, drc]
  seed: 14
  runs: 1
  grid:
    sensors.profile: [ideal]
