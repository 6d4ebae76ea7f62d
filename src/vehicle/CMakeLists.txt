# Placeholder until the vehicle domain has sources.
add_library(arclmi_vehicle INTERFACE)
target_include_directories(arclmi_vehicle INTERFACE ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(arclmi_vehicle INTERFACE Eigen3::Eigen)
