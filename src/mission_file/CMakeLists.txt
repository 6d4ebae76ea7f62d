# The mission-file parser (scenarios/*.yaml -> the flights of scenario/flight.hpp), above the
# scenario's types and the file formats of arclmi_config.
add_library(arclmi_mission_file STATIC
  mission_file.cpp)
target_include_directories(arclmi_mission_file PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(arclmi_mission_file
  PUBLIC arclmi_scenario arclmi_config yaml-cpp
  PRIVATE arclmi_controller_registry arclmi_vehicle_params arclmi_warnings)
