# Tests of the control domain.
arclmi_add_test(test_arc_channel SOURCES test_arc_channel.cpp LIBS arclmi_control)
