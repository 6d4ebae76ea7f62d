# One static library per domain (a folder: src/<folder>, include/arclmi/<folder>); a folder links
# and includes only folders of a lower layer (cmake/Layers.cmake, checked at configure time;
# docs/architecture.md draws them):
#   0 report (files: CSV, JSON, figures, staging), lmi, vehicle, env, guidance
#   1 sensors, allocation, control, sim          2 estimation
#   3 controllers, config (file formats)         4 scenario (the flights, no clock, no file)
#   5 mission_file (the parser), runner (timing, staging, outputs, reports)
#   6 campaign                                   7 apps
add_subdirectory(report)
add_subdirectory(config)
add_subdirectory(lmi)
add_subdirectory(vehicle)
add_subdirectory(allocation)
add_subdirectory(env)
add_subdirectory(sensors)
add_subdirectory(estimation)
add_subdirectory(guidance)
add_subdirectory(control)
add_subdirectory(controllers)
add_subdirectory(sim)
add_subdirectory(scenario)
add_subdirectory(mission_file)
add_subdirectory(runner)
add_subdirectory(campaign)
