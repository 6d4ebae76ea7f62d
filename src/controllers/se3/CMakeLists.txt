# Lee's geometric tracking controller on SE(3) and its integral variant: "se3", "se3-i".
add_library(arclmi_controller_se3 STATIC
  se3_controller.cpp
  se3_flight_controller.cpp)
target_include_directories(arclmi_controller_se3 PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(arclmi_controller_se3
  PUBLIC arclmi_baseline_controllers arclmi_control arclmi_guidance arclmi_vehicle_params
         Eigen3::Eigen
  PRIVATE arclmi_warnings)
