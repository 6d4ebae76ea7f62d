# Tests of the scenario domain are added here.
