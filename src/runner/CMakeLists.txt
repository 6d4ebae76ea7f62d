# The runner: what a run does around the loop, for `arclmi run`, `arclmi compare` and the
# campaigns: the flights timed (timed_flight.cpp: the loop reads no clock), the result directory
# staged, the logs, summary.json, figures and report.html written.
add_library(arclmi_runner STATIC
  mission_output.cpp
  mission_runs.cpp
  manipulator_run.cpp
  timed_flight.cpp)
target_include_directories(arclmi_runner PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(arclmi_runner
  PUBLIC arclmi_scenario arclmi_report nlohmann_json::nlohmann_json Eigen3::Eigen
  # summary.json states the controller's model as the keys of a vehicle file (VehicleYaml)
  PRIVATE arclmi_config arclmi_warnings)
