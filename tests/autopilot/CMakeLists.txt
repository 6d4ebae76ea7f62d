# Tests of the autopilot domain are added here.
