# Package delivery (thesis Section 3.3.1) flown with the controller's model off the vehicle: the
# model's mass, body inertia and drag each 1/1.3, 1 or 1/0.7 of the flown IRIS's (the vehicle
# 1.3 x, 1 x or 0.7 x what the controller was designed for), without and with light Dryden
# turbulence (a fresh seed per run). The 0.5 kg package is never told to the controller.
#   arclmi campaign run campaigns/model-mismatch-delivery.yaml --out results/model-mismatch
# docs/autopilot.md "Model mismatch" has the results.
campaign:
  name: model-mismatch-delivery
  description: "package delivery, controller model's mass, inertia, drag 1/1.3 .. 1/0.7 of the vehicle"
  mission: ../scenarios/package-delivery.yaml
  controllers: [arc-lmi]
  seed: 613
  runs: 3
  grid:
    wind.turbulence.model: [none, dryden]
    controller.model.mass_factor: [0.769231, 1.0, 1.428571]
    controller.model.inertia_factor: [0.769231, 1.0, 1.428571]
    controller.model.drag_factor: [0.769231, 1.0, 1.428571]
  vary:
    wind.turbulence.seed: seed
