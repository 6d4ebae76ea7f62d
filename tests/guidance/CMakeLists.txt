# Tests of the guidance domain are added here.
