# Tests of the env domain are added here.
