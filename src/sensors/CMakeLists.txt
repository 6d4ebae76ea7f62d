# Sensor models (IMU, barometer, magnetometer, GNSS) of named real parts, seeded with env's streams.
add_library(arclmi_sensors STATIC
  sensor_specs.cpp
  sensor_models.cpp)
target_include_directories(arclmi_sensors PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(arclmi_sensors PUBLIC Eigen3::Eigen arclmi_env PRIVATE arclmi_warnings)
