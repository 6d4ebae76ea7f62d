# Placeholder until the env domain has sources.
add_library(arclmi_env INTERFACE)
target_include_directories(arclmi_env INTERFACE ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(arclmi_env INTERFACE Eigen3::Eigen)
