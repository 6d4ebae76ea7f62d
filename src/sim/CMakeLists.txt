# The simulation loop. integrators.hpp is header-only (Boost.Odeint).
add_library(arclmi_sim INTERFACE)
target_include_directories(arclmi_sim INTERFACE ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(arclmi_sim INTERFACE Eigen3::Eigen Boost::headers)
