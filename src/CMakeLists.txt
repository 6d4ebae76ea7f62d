# One static library per domain; the link lines below are the dependency direction:
# {lmi, vehicle, env, guidance} <- control <- sim <- scenario <- apps; config and report are the I/O edge.
add_subdirectory(report)
add_subdirectory(config)
add_subdirectory(lmi)
add_subdirectory(vehicle)
add_subdirectory(env)
add_subdirectory(guidance)
add_subdirectory(control)
add_subdirectory(sim)
add_subdirectory(scenario)
