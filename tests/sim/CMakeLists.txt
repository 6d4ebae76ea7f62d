# Tests of the sim domain: plant stepping and the zero-order-hold multi-rate loop.
arclmi_add_test(sim_test
  SOURCES plant_step_test.cpp multi_rate_loop_test.cpp rk4_unrolled_test.cpp
  LIBS arclmi_sim arclmi_vehicle)
