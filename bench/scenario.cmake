# The whole closed loop (plant RK4 at 1 ms, wind, autopilot, guidance) on the thesis missions.
arclmi_add_benchmark(bench_missions SOURCES bench_missions.cpp LIBS arclmi_runner)
# The flight-envelope sweeps (docs/autopilot.md "Flight envelope"; scripts/envelope-sweeps.sh):
# a plain program, not a benchmark, that flies campaign files and prints their tables.
add_executable(envelope_sweep envelope_sweep.cpp)
target_link_libraries(envelope_sweep PRIVATE arclmi_campaign_runner arclmi_warnings)
