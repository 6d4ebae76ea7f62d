# Tests of the vehicle domain are added here.
