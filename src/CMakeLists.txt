# One static library per domain; the link lines below are the dependency direction:
# {lmi, vehicle, env, guidance} <- {control, allocation} <- autopilot <- sim <- scenario <- campaign
# <- apps;
# {vehicle, env} <- sensors <- estimation (the navigation the controllers fly on);
# config (file formats) and report (CSV, JSON, figures) are the I/O edge.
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
add_subdirectory(campaign)
