# Tests of the control domain are added here.
