# PX4's multicopter cascade (position, attitude, rate, hover-thrust estimator) and its entry "px4".
add_library(arclmi_controller_px4 STATIC
  attitude_control.cpp
  hover_thrust_estimator.cpp
  params.cpp
  position_control.cpp
  px4_cascade.cpp
  px4_controller.cpp
  rate_control.cpp)
target_include_directories(arclmi_controller_px4 PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(arclmi_controller_px4
  PUBLIC arclmi_baseline_controllers arclmi_control arclmi_guidance arclmi_vehicle_params
         Eigen3::Eigen
  PRIVATE arclmi_warnings)
