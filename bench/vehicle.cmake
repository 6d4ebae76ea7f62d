# Open-loop quadrotor plant (thesis Section 3.1): simulated seconds per wall second at 1 ms RK4.
arclmi_add_benchmark(bench_vehicle SOURCES bench_vehicle.cpp
  LIBS arclmi_sim arclmi_vehicle arclmi_env)
