---
waypoints: !!seq
  - {n_m: 0x10, e_m: .inf, h_m: 1e400, hold_s: -1}
...
---
