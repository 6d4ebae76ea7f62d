# The building inspection on the true state (sensors: ideal, the mission's default) with every
# registered controller over the Dryden seeds 1-20: the reference beside sensors-inspection.yaml.
# `arclmi campaign run` flies the ARC-LMI family (the built-in mission's design values are
# theirs); scripts/sensor-sweeps.sh flies every registered controller on the same samples
# (build/bench/envelope_sweep --controllers all, each other controller with its defaults).
#   arclmi campaign run campaigns/sensors-inspection-ideal.yaml --out results/sensors-inspection-ideal
campaign:
  name: sensors-inspection-ideal
  description: "building inspection on the true state, Dryden seeds 1-20, the ARC-LMI family (every controller: scripts/sensor-sweeps.sh)"
  mission: building-inspection
  controllers: [arc-lmi, direct-adaptive, drc]
  seed: 14
  runs: 1
  grid:
    sensors.profile: [ideal]
    wind.turbulence.seed: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20]
