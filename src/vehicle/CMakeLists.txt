# The quadrotor vehicle. Two libraries, so that a controller can know the vehicle without the plant:
#   arclmi_vehicle_params  Table 3.1 parameters, payload (Table 3.2), rotor geometry (3.18)-(3.22)
#   arclmi_vehicle         the 6-DOF plant model of Appendix B (on the parameters)
add_library(arclmi_vehicle_params STATIC
  quadrotor_params.cpp
  payload.cpp
  rotor_geometry.cpp)
target_include_directories(arclmi_vehicle_params PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(arclmi_vehicle_params PUBLIC Eigen3::Eigen PRIVATE arclmi_warnings)

add_library(arclmi_vehicle STATIC
  quadrotor_model.cpp)
target_include_directories(arclmi_vehicle PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(arclmi_vehicle PUBLIC arclmi_vehicle_params Eigen3::Eigen
  PRIVATE arclmi_warnings)
