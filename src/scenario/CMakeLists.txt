# Placeholder until the scenario domain has sources.
add_library(arclmi_scenario INTERFACE)
target_include_directories(arclmi_scenario INTERFACE ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(arclmi_scenario INTERFACE Eigen3::Eigen)
