# The controllers compared seed for seed: the building inspection (Dryden turbulence and a 7 m/s
# gust) flown by each controller on the same 50 drawn turbulence seeds (every controller flies
# every draw). The thesis's comparison controllers are ARC-LMI and its two switches
# (direct-adaptive: no robust term; drc: estimates frozen).
#   arclmi campaign run campaigns/controllers-over-seeds.yaml --out results/controllers-over-seeds
# docs/campaigns.md "Shipped campaigns" has the results.
campaign:
  name: controllers-over-seeds
  description: "building inspection, 50 turbulence seeds, each controller on every seed"
  mission: ../scenarios/building-inspection.yaml
  controllers: [arc-lmi, direct-adaptive, drc]
  seed: 42
  runs: 50
  vary:
    wind.turbulence.seed: seed
