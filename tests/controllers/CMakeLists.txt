# Tests of the flight controllers.
add_subdirectory(arc_lmi)
add_subdirectory(px4)
add_subdirectory(se3)
add_subdirectory(indi)
# The baselines behind the seam, through the registry.
arclmi_add_test(baseline_controller_test SOURCES baseline_controller_test.cpp
  LIBS arclmi_controller_registry arclmi_controller_px4 arclmi_controller_se3 arclmi_vehicle)
