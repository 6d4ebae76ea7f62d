# Tests of the env domain: wind, turbulence, gusts.
arclmi_add_test(test_env_parameters SOURCES test_dryden_parameters.cpp LIBS arclmi_env)
arclmi_add_test(test_env_rng SOURCES test_simulink_rng.cpp test_random.cpp LIBS arclmi_env)
arclmi_add_test(test_env_gust SOURCES test_gust_constant.cpp LIBS arclmi_env)
arclmi_add_test(test_env_discretisation SOURCES test_dryden_discretisation.cpp LIBS arclmi_env)
arclmi_add_test(test_env_statistics SOURCES test_dryden_statistics.cpp LIBS arclmi_env)
arclmi_add_test(test_env_wind_file SOURCES test_wind_file.cpp LIBS arclmi_config arclmi_env)
arclmi_add_test(test_env_wind_cli SOURCES test_wind_cli.cpp LIBS arclmi_report nlohmann_json::nlohmann_json)
add_dependencies(test_env_wind_cli arclmi)
