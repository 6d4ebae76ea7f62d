# The cascaded ARC-LMI quadrotor autopilot (thesis Section 3.2) and its controller entries.
add_library(arclmi_arc_lmi STATIC
  autopilot.cpp
  position_wind_law.cpp
  channels.cpp
  arc_lmi_controller.cpp)
target_include_directories(arclmi_arc_lmi PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(arclmi_arc_lmi
  PUBLIC arclmi_controllers arclmi_control arclmi_allocation arclmi_guidance arclmi_lmi
         arclmi_vehicle_params Eigen3::Eigen
  PRIVATE arclmi_warnings)
