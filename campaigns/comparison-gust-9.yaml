# The controller comparison (thesis Figures 3.16-3.17) with its downward gust at the thesis's
# 7 m/s and at 9 m/s: each controller flies both (docs/autopilot.md "Flight envelope").
#   arclmi campaign run campaigns/comparison-gust-9.yaml --out results/comparison-gust-9
campaign:
  name: comparison-gust-9
  description: "controller comparison, downward gust 7 and 9 m/s, every controller"
  mission: ../scenarios/controller-comparison.yaml
  controllers: [arc-lmi, direct-adaptive, drc]
  seed: 9
  runs: 1
  grid:
    wind.gusts[0].peak_ned_mps: [[0, 0, 7], [0, 0, 9]]
