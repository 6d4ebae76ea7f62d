# Package delivery (thesis Section 3.3.1) across steady winds: speed 0-8 m/s from 8 directions,
# without and with light Dryden turbulence (MIL-F-8785C, W20 = 7.7 m/s; a fresh seed per run).
# The 0.5 kg package and its drop, the waypoints and timing are the shipped mission's
# (scenarios/package-delivery.yaml). In calm air the 3 draws of a cell fly the same flight.
#   arclmi campaign run campaigns/delivery-wind-envelope.yaml --out results/delivery-wind
# docs/campaigns.md "Shipped campaigns" has the results; report.html draws the envelope.
campaign:
  name: delivery-wind-envelope
  description: "package delivery, steady wind 0-8 m/s x 8 directions, turbulence off and on"
  mission: ../scenarios/package-delivery.yaml
  controllers: [arc-lmi]
  seed: 331
  runs: 3
  grid:
    wind.turbulence.model: [none, dryden]
    wind.constant.speed_mps: [0, 1, 2, 3, 4, 5, 6, 7, 8]
    wind.constant.from_deg: [0, 45, 90, 135, 180, 225, 270, 315]
  vary:
    wind.turbulence.seed: seed
