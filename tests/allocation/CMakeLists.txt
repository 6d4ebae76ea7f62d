# Tests of the allocation domain (the shared allocation, sequential desaturation at the rotor
# limits), checked against the plant's forward mixing.
arclmi_add_test(allocation_test
  SOURCES allocation_test.cpp desaturation_test.cpp
  LIBS arclmi_allocation arclmi_vehicle)
