# The runner: what a run does around the loop (the flights timed, the result directory staged,
# the logs, summary.json, figures and report.html written) for `arclmi run` and `arclmi compare`.
add_library(arclmi_runner STATIC
  mission_output.cpp
  mission_runs.cpp
  manipulator_run.cpp)
target_include_directories(arclmi_runner PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(arclmi_runner
  PUBLIC arclmi_scenario arclmi_report nlohmann_json::nlohmann_json Eigen3::Eigen
  # summary.json states the controller's model as the keys of a vehicle file (VehicleYaml)
  PRIVATE arclmi_config arclmi_warnings)
