# The flights without I/O: the quadrotor's closed loop (FlyMission) and its record, the thesis
# missions as configurations, the comparison's plan and table, the single-link manipulator
# (Section 2.3). No clock, no file: the runner (src/runner) times the flights and writes them.
add_library(arclmi_scenario STATIC
  flight.cpp
  plant_truth.cpp
  missions.cpp
  comparison.cpp
  manipulator.cpp)
target_include_directories(arclmi_scenario PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(arclmi_scenario
  PUBLIC arclmi_sim arclmi_controllers arclmi_control arclmi_lmi arclmi_env arclmi_guidance
         arclmi_vehicle arclmi_estimation arclmi_report Eigen3::Eigen
         nlohmann_json::nlohmann_json
         arclmi_controller_registry arclmi_arc_lmi
  PRIVATE arclmi_warnings)
