# The simulation loop: integrators (header-only, Boost.Odeint), plant stepping, ZOH multi-rate loop.
add_library(arclmi_sim STATIC
  plant_step.cpp)
target_include_directories(arclmi_sim PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(arclmi_sim PUBLIC Eigen3::Eigen Boost::headers arclmi_vehicle
  PRIVATE arclmi_warnings)
