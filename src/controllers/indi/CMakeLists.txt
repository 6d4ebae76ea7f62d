# Cascaded incremental nonlinear dynamic inversion: "indi".
add_library(arclmi_controller_indi STATIC
  indi_controller.cpp
  indi_flight_controller.cpp)
target_include_directories(arclmi_controller_indi PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(arclmi_controller_indi
  PUBLIC arclmi_baseline_controllers arclmi_control arclmi_guidance arclmi_vehicle_params
         Eigen3::Eigen
  PRIVATE arclmi_warnings)
