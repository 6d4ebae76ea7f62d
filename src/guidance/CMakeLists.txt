# Placeholder until the guidance domain has sources.
add_library(arclmi_guidance INTERFACE)
target_include_directories(arclmi_guidance INTERFACE ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(arclmi_guidance INTERFACE Eigen3::Eigen)
