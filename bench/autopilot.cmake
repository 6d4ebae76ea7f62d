# One Autopilot::Update() of the cascaded ARC-LMI autopilot (thesis Section 3.2).
arclmi_add_benchmark(bench_autopilot SOURCES bench_autopilot.cpp
  LIBS arclmi_arc_lmi arclmi_vehicle)
