# Control allocation: thrust and torques -> rotor speed commands within the rotor limits (on the
# vehicle's parameters, not its plant model): the shared Allocate() and the sequential
# desaturation.
add_library(arclmi_allocation STATIC
  allocation.cpp
  desaturation.cpp)
target_include_directories(arclmi_allocation PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(arclmi_allocation PUBLIC arclmi_vehicle_params Eigen3::Eigen
  PRIVATE arclmi_warnings)
