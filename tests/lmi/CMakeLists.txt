# Tests of the lmi domain are added here.
