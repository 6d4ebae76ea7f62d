# The cascaded ARC-LMI quadrotor autopilot (thesis Section 3.2).
add_library(arclmi_arc_lmi STATIC
  autopilot.cpp
  channels.cpp)
target_include_directories(arclmi_arc_lmi PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(arclmi_arc_lmi
  PUBLIC arclmi_control arclmi_guidance arclmi_lmi arclmi_vehicle Eigen3::Eigen
  PRIVATE arclmi_warnings)
