# The quadrotor plant: Table 3.1 parameters, the 6-DOF model of Appendix B, mixing, payload.
add_library(arclmi_vehicle STATIC
  quadrotor_params.cpp
  quadrotor_model.cpp
  payload.cpp)
target_include_directories(arclmi_vehicle PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(arclmi_vehicle PUBLIC Eigen3::Eigen PRIVATE arclmi_warnings)
