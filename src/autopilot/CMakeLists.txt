# Placeholder until the autopilot domain has sources.
add_library(arclmi_autopilot INTERFACE)
target_include_directories(arclmi_autopilot INTERFACE ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(arclmi_autopilot INTERFACE Eigen3::Eigen)
