# Tests of the navigation filter: consistency (NEES over Monte Carlo runs), alignment, bias
# convergence, GPS dropout and outliers, delayed fusion; driven by kinematic trajectories and the
# plant.
arclmi_add_test(estimation_test SOURCES navigation_filter_test.cpp
  LIBS arclmi_estimation arclmi_sensors arclmi_vehicle arclmi_sim arclmi_scenario)
# The covariance prediction from F's blocks against the dense F P F^T.
arclmi_add_test(covariance_prediction_test SOURCES covariance_prediction_test.cpp
  LIBS arclmi_estimation)
