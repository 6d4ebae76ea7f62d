add_library(arclmi_env STATIC
  constant_wind.cpp
  dryden_parameters.cpp
  dryden.cpp
  gust.cpp
  random.cpp
  simulink_random.cpp
  wind_field.cpp)
target_include_directories(arclmi_env PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(arclmi_env PUBLIC Eigen3::Eigen Boost::headers PRIVATE arclmi_warnings)
