# Benchmarks (Google Benchmark). Run them with build/bench/<name>; never timed assertions in tests.
function(arclmi_add_benchmark name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} benchmark::benchmark_main arclmi_warnings)
endfunction()

# One fragment per domain with benchmarks.
include(lmi.cmake)
include(control.cmake)
include(vehicle.cmake)
include(autopilot.cmake)
include(scenario.cmake)
include(estimation.cmake)
# The result files (log.csv) of a run.
arclmi_add_benchmark(bench_report SOURCES bench_report.cpp LIBS arclmi_scenario)
