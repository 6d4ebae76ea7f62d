# The ARC-LMI channel law (thesis Section 2.2) and its feedback design (Lemma 2.1.1).
add_library(arclmi_control STATIC
  arc_channel.cpp
  channel_design.cpp)
target_include_directories(arclmi_control PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(arclmi_control PUBLIC arclmi_lmi Eigen3::Eigen PRIVATE arclmi_warnings)
