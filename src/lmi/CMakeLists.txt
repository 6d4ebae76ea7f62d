# Lemma 2.1.1: polytopic state-feedback synthesis (CSDP backend) and its verification.
add_library(arclmi_lmi STATIC
  csdp_backend.cpp
  synthesis.cpp
  synthesis_memo.cpp)
target_include_directories(arclmi_lmi PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(arclmi_lmi
  PUBLIC Eigen3::Eigen
  PRIVATE CSDP::csdp arclmi_warnings)
