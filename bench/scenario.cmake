# The whole closed loop (plant RK4 at 1 ms, wind, autopilot, guidance) on the thesis missions.
arclmi_add_benchmark(bench_missions SOURCES bench_missions.cpp LIBS arclmi_scenario)
