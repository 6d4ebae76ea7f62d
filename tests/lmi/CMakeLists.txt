# Tests of the lmi domain.
arclmi_add_test(test_lmi_synthesis
  SOURCES test_manipulator.cpp test_synthesis.cpp
  LIBS arclmi_lmi)
