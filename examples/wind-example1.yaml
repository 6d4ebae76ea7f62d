# Thesis Example 1 (package delivery, Section 3.3.1): a constant 1 m/s wind. The text says
# "north-east", the captions of Figs. 3.13 and 3.16 say "NW" (errata item 24); we follow the
# figures and the Simulink convention (the direction the wind comes FROM): from the north-west.
wind:
  constant: {speed_mps: 1.0, from_deg: 315}
