# Package delivery (thesis Section 3.3.1) with payloads 0.5-1.9 kg (3.18 kg in all at 1.9 kg:
# hover at 0.89 of the rotor speed limit), the shipped 1 m/s wind (docs/autopilot.md "Flight
# envelope").
#   arclmi campaign run campaigns/delivery-payloads.yaml --out results/delivery-payloads
campaign:
  name: delivery-payloads
  description: "package delivery, payload 0.5-1.9 kg, arc-lmi"
  mission: ../scenarios/package-delivery.yaml
  controllers: [arc-lmi]
  seed: 19
  runs: 1
  grid:
    payload.mass_kg: [0.5, 1.0, 1.5, 1.7, 1.9]
