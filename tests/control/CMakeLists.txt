# Tests of the control domain.
arclmi_add_test(test_arc_channel SOURCES test_arc_channel.cpp test_arc_channel_fixed.cpp
  test_tanh.cpp
  LIBS arclmi_control)
arclmi_add_test(test_channel_design SOURCES test_channel_design.cpp LIBS arclmi_control)
arclmi_add_test(test_filters_geometry SOURCES test_filters_geometry.cpp LIBS arclmi_control)
