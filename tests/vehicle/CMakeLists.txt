# Tests of the vehicle domain (the plant model; integration-based checks use arclmi_sim).
arclmi_add_test(vehicle_test
  SOURCES quadrotor_params_test.cpp quadrotor_model_test.cpp quadrotor_dynamics_test.cpp
          payload_test.cpp vehicle_file_test.cpp
  LIBS arclmi_vehicle arclmi_sim arclmi_config)
