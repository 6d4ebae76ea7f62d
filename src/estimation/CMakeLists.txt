# The navigation filter (error-state EKF on a delayed horizon, output predictor, alignment).
add_library(arclmi_estimation STATIC
  covariance_prediction.cpp
  navigation_filter.cpp
  navigation_system.cpp)
target_include_directories(arclmi_estimation PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(arclmi_estimation PUBLIC Eigen3::Eigen arclmi_sensors arclmi_vehicle
  PRIVATE arclmi_warnings)
