# The ARC channel step and the whole manipulator run (thesis Section 2.3).
arclmi_add_benchmark(bench_control SOURCES bench_control.cpp LIBS arclmi_control arclmi_scenario)
