# Thesis scenarios: the single-link manipulator (Section 2.3); the quadrotor missions are added here.
add_library(arclmi_scenario STATIC
  manipulator.cpp)
target_include_directories(arclmi_scenario PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(arclmi_scenario
  PUBLIC arclmi_control arclmi_lmi arclmi_sim arclmi_report arclmi_config Eigen3::Eigen
  PRIVATE nlohmann_json::nlohmann_json arclmi_warnings)
# The quadrotor missions of Section 3.3 (closed-loop runner, mission definitions, outputs).
target_sources(arclmi_scenario PRIVATE flight.cpp missions.cpp mission_output.cpp comparison.cpp)
target_link_libraries(arclmi_scenario PUBLIC arclmi_controller_registry arclmi_arc_lmi arclmi_env arclmi_guidance arclmi_vehicle arclmi_estimation)
# Mission files (scenarios/*.yaml): the reader builds FlightConfig, so it is compiled here (header
# include/arclmi/config/mission_file.hpp, beside the other user-file readers of arclmi_config).
target_sources(arclmi_scenario PRIVATE ${PROJECT_SOURCE_DIR}/src/config/mission_file.cpp)
