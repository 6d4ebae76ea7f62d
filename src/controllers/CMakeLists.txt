# Flight controllers behind one seam (flight_controller.hpp), three layers of libraries:
#   arclmi_controllers          the interface: Measurement, Reference, Command, telemetry, design
#   arclmi_arc_lmi, ...         one library per controller folder (the ARC-LMI cascade and the
#                               baselines of docs/baselines.md)
#   arclmi_controller_registry  the registry: every controller's name, schema and factory
add_library(arclmi_controllers STATIC
  flight_controller.cpp)
target_include_directories(arclmi_controllers PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(arclmi_controllers
  PUBLIC arclmi_allocation arclmi_guidance arclmi_vehicle_params Eigen3::Eigen
         nlohmann_json::nlohmann_json
  PRIVATE arclmi_warnings)

# What the baselines share behind the seam (measurement conversion, fallback, allocation call).
add_library(arclmi_baseline_controllers STATIC
  baseline_controller.cpp)
target_include_directories(arclmi_baseline_controllers PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(arclmi_baseline_controllers
  PUBLIC arclmi_controllers arclmi_control arclmi_allocation Eigen3::Eigen
  PRIVATE arclmi_warnings)

add_subdirectory(arc_lmi)
add_subdirectory(px4)
add_subdirectory(se3)
add_subdirectory(indi)

add_library(arclmi_controller_registry STATIC
  registry.cpp)
target_include_directories(arclmi_controller_registry PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(arclmi_controller_registry
  PUBLIC arclmi_controllers
  PRIVATE arclmi_arc_lmi arclmi_controller_px4 arclmi_controller_se3 arclmi_controller_indi
          arclmi_warnings)
