add_library(arclmi_config
  yaml_view.cpp
  polytope_file.cpp
  vehicle_file.cpp
  wind_file.cpp
  sensors_file.cpp)
target_include_directories(arclmi_config PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(arclmi_config PUBLIC yaml-cpp Eigen3::Eigen PRIVATE arclmi_warnings)
target_link_libraries(arclmi_config PUBLIC arclmi_vehicle)
target_link_libraries(arclmi_config PUBLIC arclmi_lmi)
target_link_libraries(arclmi_config PUBLIC arclmi_env)
target_link_libraries(arclmi_config PUBLIC arclmi_estimation)
# One open per input file, with a size limit (report/input_file.hpp, the I/O edge).
target_link_libraries(arclmi_config PRIVATE arclmi_report)
