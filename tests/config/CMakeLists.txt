# Tests of the config domain.
