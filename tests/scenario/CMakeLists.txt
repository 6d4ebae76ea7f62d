# Tests of the scenario domain.
arclmi_add_test(test_manipulator SOURCES test_manipulator.cpp LIBS arclmi_scenario)
arclmi_add_test(test_manipulator_cli SOURCES test_manipulator_cli.cpp LIBS arclmi_report
  nlohmann_json::nlohmann_json)
add_dependencies(test_manipulator_cli arclmi)
arclmi_add_test(mission_test SOURCES mission_test.cpp LIBS arclmi_runner)
arclmi_add_test(mission_cli_test SOURCES mission_cli_test.cpp LIBS arclmi_report util
  nlohmann_json::nlohmann_json)
add_dependencies(mission_cli_test arclmi)
arclmi_add_test(mission_file_test SOURCES mission_file_test.cpp LIBS arclmi_runner arclmi_mission_file)
arclmi_add_test(comparison_test SOURCES comparison_test.cpp LIBS arclmi_scenario)
arclmi_add_test(compare_cli_test SOURCES compare_cli_test.cpp LIBS arclmi_report arclmi_controller_registry
  nlohmann_json::nlohmann_json)
add_dependencies(compare_cli_test arclmi)
arclmi_add_test(example_mission_test SOURCES example_mission_test.cpp LIBS arclmi_mission_file)
arclmi_add_test(banked_turn_test SOURCES banked_turn_test.cpp LIBS arclmi_mission_file)
arclmi_add_test(sensors_in_loop_test SOURCES sensors_in_loop_test.cpp LIBS arclmi_runner arclmi_mission_file)
# The baselines (px4, se3, se3-i, indi) on the shipped missions.
arclmi_add_test(baseline_missions_test SOURCES baseline_missions_test.cpp
  LIBS arclmi_mission_file)
arclmi_add_test(envelope_test SOURCES envelope_test.cpp LIBS arclmi_mission_file)
# The controller's own model (controller.model) and flights with the model off the vehicle.
arclmi_add_test(controller_model_test SOURCES controller_model_test.cpp
  LIBS arclmi_runner arclmi_mission_file)
arclmi_add_test(sensors_bounds_test SOURCES sensors_bounds_test.cpp LIBS arclmi_mission_file)
# The flight figures' data, thinned to their pixels.
arclmi_add_test(flight_figures_test SOURCES flight_figures_test.cpp LIBS arclmi_runner)
# The loop on its parts (plant, wind, reference, controller, loop config).
arclmi_add_test(flight_parts_test SOURCES flight_parts_test.cpp LIBS arclmi_scenario)
