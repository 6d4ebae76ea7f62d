# Guidance: trajectory generator (3.81)-(3.85), heading (Algorithm 1), waypoint sequencing.
add_library(arclmi_guidance STATIC
  trajectory.cpp
  heading.cpp
  planned_path.cpp
  waypoints.cpp)
target_include_directories(arclmi_guidance PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(arclmi_guidance PUBLIC Eigen3::Eigen PRIVATE arclmi_warnings)
