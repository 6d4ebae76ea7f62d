# Tests of the guidance domain are added here.
arclmi_add_test(guidance_test
  SOURCES trajectory_test.cpp heading_test.cpp waypoints_test.cpp planned_path_test.cpp
  LIBS arclmi_guidance)
