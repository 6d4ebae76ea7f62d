# Tests of the sim domain are added here.
