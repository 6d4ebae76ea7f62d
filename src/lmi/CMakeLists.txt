# Placeholder until the lmi domain has sources.
add_library(arclmi_lmi INTERFACE)
target_include_directories(arclmi_lmi INTERFACE ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(arclmi_lmi INTERFACE Eigen3::Eigen)
