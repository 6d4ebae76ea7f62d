# Tests of the ARC-LMI cascade (controllers/arc_lmi).
arclmi_add_test(test_autopilot_design SOURCES test_autopilot_design.cpp
  LIBS arclmi_arc_lmi arclmi_vehicle)
arclmi_add_test(test_autopilot_update SOURCES test_autopilot_update.cpp
  LIBS arclmi_arc_lmi arclmi_sim arclmi_vehicle)
# Replaces malloc with a counter: its own binary, so no other test runs under it.
arclmi_add_test(test_no_allocation SOURCES test_no_allocation.cpp
  LIBS arclmi_arc_lmi arclmi_sim arclmi_vehicle)
# The certified bound (2.40) checked over a flight.
arclmi_add_test(test_certified_bound SOURCES test_certified_bound.cpp
  LIBS arclmi_arc_lmi arclmi_sim arclmi_vehicle)
# The position channels' wind law against the plant's drag.
arclmi_add_test(test_position_wind_law SOURCES test_position_wind_law.cpp
  LIBS arclmi_arc_lmi arclmi_vehicle)
