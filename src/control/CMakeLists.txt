# Placeholder until the control domain has sources.
add_library(arclmi_control INTERFACE)
target_include_directories(arclmi_control INTERFACE ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(arclmi_control INTERFACE Eigen3::Eigen)
